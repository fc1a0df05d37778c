# A phase oscillator with N = 5 inputs whose gains follow schedules (linear ramps, steps,
# an expression of time, and an event), coupled to five source oscillators. Each gain
# switches on at a different time, so the compromise frequency moves as inputs join.
#   stylephase run examples/five_inputs.sps

oscillator s1 = phase { omega = 4.0 rad/s }
oscillator s2 = phase { omega = 4.2 rad/s; initial = 0.5 rad }
oscillator s3 = phase { omega = 4.4 rad/s; initial = 1 rad }
oscillator s4 = phase { omega = 4.6 rad/s; initial = 1.5 rad }
oscillator s5 = phase { omega = 4.8 rad/s; initial = 2 rad }

oscillator pg = phase {
  omega = 4.2 rad/s
  input s1.phase gain k1 = schedule linear { 0 s: 0 /s, 5 s: 2 /s }
  input s2.phase gain k2 = schedule step { 0 s: 0 /s, 4 s: 1 /s, 8 s: 2 /s }
  input s3.phase gain k3 = 2 /s * (1 - exp(-t / 2 s))
  input s4.phase gain k4 = after(t > 10 s) * 1.5 /s
  input s5.phase gain k5 = when(s1.omega > 4.5 rad/s, 1 /s, 0.5 /s) offset 0.3 rad
}

experiment five {
  duration = 20 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pg.phase, pg.omega, s1.phase, s5.phase]
}
