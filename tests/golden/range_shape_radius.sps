body p {
  link base { shape = sphere(radius = 0 m); mass = 1 kg }
}
