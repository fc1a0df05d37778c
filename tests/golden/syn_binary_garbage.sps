param x = 1
ÿş garbage
