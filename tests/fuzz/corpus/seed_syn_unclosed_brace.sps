body b {
  link a { mass = 1 kg; shape = sphere(0.1 m) }
