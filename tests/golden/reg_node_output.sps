ground { model = spring_damper }; body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg; contact c = [0, 0, -0.1] m }
}
estimator cop = cop_phase {
  signal = p.cop[0]
}
oscillator b = phase {
  omega = 6 rad/s
  input cop.phas gain 10 /s
}
