ground { model = spring_damper }; body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg; contact c = [0, 0, -0.1] m }
}
estimator cop = cop_phase {
  signal = p.cop[0]
  cutoff = -8 Hz
}
