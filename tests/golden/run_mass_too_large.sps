# m*g overflowed: NaN at the first step.
body b { position = [0, 0, 1] m; link l { shape = sphere(0.1 m); mass = 1e308 kg } }
body c { link l { shape = sphere(0.1 m); mass = 1 kg; inertia = diag(1e40, 1e40, 1e40) kg*m^2 } }
