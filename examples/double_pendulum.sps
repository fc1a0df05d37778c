# An undamped double pendulum released from (1.2, -0.6) rad: chaotic, energy conserving.
# world { integrator = rk4 }: Bullet's RK4, which conserves the energy of such a chain to ~1e-11
# over 10 s at 0.5 ms (tests/world/double_pendulum_test.cc; semi-implicit Euler: ~1e-2).
world { gravity = [0, 0, -9.81] m/s^2; integrator = rk4 }
ground { model = none }

body dp {
  fixed_base = true
  position = [0, 0, 2] m
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link upper {
    parent = support
    joint = revolute { axis = [0, 1, 0]; initial = 1.2 rad }
    shape = capsule(radius = 0.02 m, length = 0.5 m); shape_offset = [0, 0, -0.25] m
    mass = 1 kg; com = [0, 0, -0.25] m
    inertia = diag(0.01, 0.02, 0.01) kg*m^2
  }
  link lower {
    parent = upper
    origin = [0, 0, -0.5] m
    joint = revolute { axis = [0, 1, 0]; initial = -0.6 rad }
    shape = capsule(radius = 0.02 m, length = 0.6 m); shape_offset = [0, 0, -0.3] m
    mass = 0.8 kg; com = [0, 0, -0.3] m
    inertia = diag(0.01, 0.015, 0.01) kg*m^2
  }
}

experiment chaos {
  duration = 10 s
  step = 0.5 ms
  record_every = 5 ms
  record = [dp.upper.angle, dp.lower.angle]
}
