# The Python tests' pendulum (tests/python/): released at `amp`, metrics over windows, a sweep
# of the amplitude; the largest amplitude swings below -12 deg and counts as a fall.
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }
param amp = 10 deg
body pendulum {
  fixed_base = true
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    joint = revolute { axis = [0, 1, 0]; initial = amp }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    mass = 1 kg
  }
}
experiment e {
  duration = 2 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity, pendulum.arm.pos]
  fall when pendulum.arm.angle < -12 deg
  metric peak = max(pendulum.arm.angle)
  metric low = min(pendulum.arm.angle)
  metric late = mean(pendulum.arm.angle) from 1.5 s
  metric after_end = mean(pendulum.arm.angle) from 5 s
  sweep amp in [5, 10, 15] deg
}
