param x = atan2(1)
param y = sin(1, 2)
