body p {
  link base { shape = sphre(0.1 m); mass = 1 kg }
}
