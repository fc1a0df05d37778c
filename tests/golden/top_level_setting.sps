kp = 3
