param x = 1 m + 2 s
