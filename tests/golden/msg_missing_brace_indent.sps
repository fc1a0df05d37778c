# A missing `}` is reported where the block ends by indentation, not at the end of the file.
body b {
  link l { shape = sphere(0.1 m); mass = 1 kg
}
oscillator o = phase { omega = 1 rad/s }
experiment e { duration = 1 s }
