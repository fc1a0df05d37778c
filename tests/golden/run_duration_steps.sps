# Past the step counter, the run used to report "completed; 0 s simulated".
body b { link l { shape = sphere(0.1 m); mass = 1 kg } }
experiment e { duration = 1e300 s; step = 1 ms }
