body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  for (side, s) in [l, r] {
    link {side}_arm { parent = base; shape = sphere(0.1 m); mass = 1 kg }
  }
}
