body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  for side in [l, r] {
    link {sid}_arm { parent = base; shape = sphere(0.1 m); mass = 1 kg }
  }
}
