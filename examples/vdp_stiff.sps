# A stiff custom oscillator written as equations: Van der Pol with mu = 1000, integrated by
# CVODE BDF with the Jacobian from the equations' derivatives. Relaxation period
# (3 - 2 ln 2) mu + 7.01 mu^(-1/3) = 1614.4 s.
#   stylephase run examples/vdp_stiff.sps

oscillator_type vdp(mu = 1) {
  state x = 2
  state v = 0
  input u
  d x / dt = v
  d v / dt = mu * (1 - x^2) * v - x + u
  output phase = atan2(-v, x)
}
oscillator v1 = vdp { mu = 1000 }

integrator { method = cvode_bdf; rtol = 1e-8; atol = 1e-8 }

experiment relax {
  duration = 4000 s
  step = 50 ms
  record_every = 1 s
  record = [v1.x, v1.v, v1.phase]
}
