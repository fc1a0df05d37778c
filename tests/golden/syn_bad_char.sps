param x = 3 $ 4
