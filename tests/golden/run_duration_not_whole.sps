# duration and record_every are whole numbers of steps (the run counts steps).
body b { link l { shape = sphere(0.1 m); mass = 1 kg } }
experiment e {
  duration = 1.0003 s
  step = 1 ms
  record_every = 2.5 ms
}
