param x = 1 2
