param k = 1
param k = 2
