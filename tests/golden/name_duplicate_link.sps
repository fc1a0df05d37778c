body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  link base { shape = sphere(0.1 m); mass = 1 kg }
}
