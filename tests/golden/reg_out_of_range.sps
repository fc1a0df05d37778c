body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
estimator cop = cop_phase {
  signal = p.cop[0]
  cutoff = -8 Hz
}
