oscillator_type lin(k = 1) {
  state x = 0
  d x / dt = -k * x
}
oscillator o = lin { kk = 2 }
