body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
controller c = pd {
  kpp = 30 N*m/rad
}
