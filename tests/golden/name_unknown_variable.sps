param k = 3 * kk
