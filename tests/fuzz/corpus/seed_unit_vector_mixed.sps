body p {
  position = [1 m, 2 s, 0]
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
