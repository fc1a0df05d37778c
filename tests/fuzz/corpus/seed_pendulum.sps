# A 1 m pendulum released from 10 degrees: period about 2.006 s (paper-free sanity check).
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }

body pendulum {
  fixed_base = true
  position = [0, 0, 2] m
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    origin = [0, 0, 0] m
    joint = revolute { axis = [0, 1, 0]; initial = 10 deg }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    com = [0, 0, -1] m
    mass = 1 kg
    inertia = diag(1e-3, 1e-3, 1e-3) kg*m^2
    point tip = [0, 0, -1] m
  }
}

experiment swing {
  duration = 10 s
  step = 0.5 ms
  record_every = 5 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity]
}
