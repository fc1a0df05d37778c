world { gravity = [0, 0, -9.81] m/s }
