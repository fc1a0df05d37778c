body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
controller c = pd {
  kd = 1 N*m*s/rad
}
