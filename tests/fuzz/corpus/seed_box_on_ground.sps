# A 20 kg box dropped 1 cm onto the paper's ground model (Eqs. 16-18): it settles
# m g / (4 kp_z) = 1.6 mm into the ground on its four bottom corners.
world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

body box {
  position = [0, 0, 0.11] m
  link box {
    shape = box(0.4 m, 0.3 m, 0.2 m)
    mass = 20 kg
    for (cx, x) in [(b, -0.2), (f, 0.2)] {
      for (cy, y) in [(r, -0.15), (l, 0.15)] {
        contact {cx}{cy}_bottom = [x, y, -0.1] m
        contact {cx}{cy}_top = [x, y, 0.1] m
      }
    }
  }
}

experiment settle {
  duration = 3 s
  step = 0.5 ms
  record_every = 5 ms
  record = [box.base.height, box.contact_force, box.cop, box.support.margin]
}
