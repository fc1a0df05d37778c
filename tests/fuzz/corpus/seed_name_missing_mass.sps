body p {
  link base { shape = sphere(0.1 m) }
}
