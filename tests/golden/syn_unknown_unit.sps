param m1 = 3 kgs
