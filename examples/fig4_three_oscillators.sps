# Paper Fig. 4 (Sec. 2.2): three coupled phase oscillators. phi1 is coupled to phi2 (K1)
# and phi3 (K3); each of them is coupled back to phi1 (K2, K4). The network locks at the
# common frequency W = (K2 K4 w1 + K1 K4 w2 + K2 K3 w3)/(K2 K4 + K1 K4 + K2 K3) = 4.3857 rad/s,
# with sin(phi1 - phi2) = (W - w2)/K2 and sin(phi1 - phi3) = (W - w3)/K4 (docs/network.md;
# the paper's step-by-step w** = 4.4333 rad/s is the weak-coupling approximation).
#   stylephase run examples/fig4_three_oscillators.sps

oscillator p1 = phase {
  omega = 4.2 rad/s
  initial = 0 rad
  input p2.phase gain K1 = 1 /s
  input p3.phase gain K3 = 3 /s
}
oscillator p2 = phase {
  omega = 3.9 rad/s
  initial = 1 rad
  input p1.phase gain K2 = 2 /s
}
oscillator p3 = phase {
  omega = 4.6 rad/s
  initial = 2 rad
  input p1.phase gain K4 = 1.5 /s
}

integrator { method = arkode_erk }

experiment fig4 {
  duration = 20 s
  step = 0.5 ms
  record_every = 10 ms
  record = [p1.phase, p2.phase, p3.phase, p1.omega, p2.omega, p3.omega]
}
