param x = (1 + 2
param y = 3
