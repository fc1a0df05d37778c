body p {
  link base { parent = world; shape = sphere(0.1 m); mass = 1 kg }
}
