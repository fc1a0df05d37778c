oscillator a = phase { omega = 6 rad/s }
oscillator b = phase {
  omega = 6 rad/s
  input a.phase gain k = 10 m
}
