param a = 1 +
param b = 2
ground { kp_z = = 3 }
param c = [1, 2
param d = 4
