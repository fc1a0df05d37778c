# A parameter used above its declaration (a cycle) is not "unknown"; reported once.
param a = b * 2
param b = a + 1
param c = a
param d = e
param e = 1 m
