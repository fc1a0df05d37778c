world { gravity = [0, 0, -9.81] m/s^2; integrator = rk45 }
body p { link base { shape = sphere(0.1 m); mass = 1 kg } }
