oscillator a = phase { omega = 6 rad/s }
oscillator b = phase {
  omega = 6 rad/s
  input a.phse gain 10 /s
}
