# record_every shorter than step was silently taken as every step.
body b { link l { shape = sphere(0.1 m); mass = 1 kg } }
experiment e { duration = 1 s; step = 1 ms; record_every = 0.1 ms; record = [b.base.height] }
