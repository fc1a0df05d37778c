oscillator_type vdp(mu = 1) {
  state x = 2
  state v = 0
  d x / dt = v
}
