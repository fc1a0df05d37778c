# A pendulum driven by a torque set from Python between steps (tests/python/test_stepping.py):
# `cmd` is an external_input; a run nobody steps from outside holds its initial value 0.
world { gravity = [0, 0, -9.81] m/s^2 }
ground { model = none }
body pendulum {
  fixed_base = true
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    joint = revolute { axis = [0, 1, 0]; initial = 20 deg }
    shape = capsule(radius = 0.02 m, length = 1 m)
    shape_offset = [0, 0, -0.5] m
    mass = 1 kg
  }
}
controller cmd = external_input { initial = [0] }
controller drive = joint_torque { body = pendulum; torque = cmd.value }
experiment e {
  duration = 4 s
  step = 0.5 ms
  record_every = 5 ms
  record = [pendulum.arm.angle, pendulum.arm.velocity, pendulum.arm.torque, cmd.value]
  metric final_angle = final(pendulum.arm.angle)
  metric peak_late = max(abs(pendulum.arm.angle)) from 3 s
}
