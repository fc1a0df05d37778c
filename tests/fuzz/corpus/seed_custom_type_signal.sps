body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
oscillator_type lin(k = 1) {
  state x = 0
  d x / dt = -k * x + p.base.height
}
