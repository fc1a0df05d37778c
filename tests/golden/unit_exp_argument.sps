param x = exp(2 m)
