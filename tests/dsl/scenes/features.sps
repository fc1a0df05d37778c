# Line comments start with '#'. Statements end at a newline or ';'.
param speed = 4.2 rad/s                 # a top-level parameter; --set speed=4.0rad/s

world { gravity = [0, 0, -9.81] m/s^2 }

ground {
  model = spring_damper                 # spring_damper | bullet | none
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

body pendulum {
  fixed_base = true
  position = [0, 0, 2] m                # initial base position; also orientation = rpy(...)
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm {
    parent = support
    origin = [0, 0, 0] m
    joint = revolute { axis = [0, 1, 0]; limits = [-90 deg, 90 deg]
                       damping = 0 N*m*s/rad; armature = 0 kg*m^2; initial = 10 deg
                       effort_limit = 200 N*m }
    shape = capsule(radius = 0.02 m, length = 1 m)   # box(x, y, z) sphere(radius) cylinder(radius, length)
    shape_offset = [0, 0, -0.5] m
    mass = 1 kg
    com = [0, 0, -1] m                  # default: shape_offset
    inertia = diag(1e-3, 1e-3, 1e-3) kg*m^2    # default: from the shape and mass
    point tip = [0, 0, -1] m            # a named point (couplings, sensors)
    contact heel = [-0.05, 0.03, -0.02] m      # a ground-contact point of the paper's model
  }
}

template humanoid22(mass = 60 kg, height = 1.58 m) {
  link pelvis { shape = box(0.2 m, 0.25 m, 0.1 m); mass = 0.142 * mass }
  for (side, s) in [(l, 1), (r, -1)] {
    link {side}_hip_yaw { parent = pelvis; origin = [0, s * 0.09 m, -0.05 m]
                          joint = revolute { axis = [0, 0, 1] }; mass = 1 kg; shape = sphere(0.05 m) }
    link {side}_thigh { parent = {side}_hip_yaw; joint = revolute { axis = [0, 1, 0] }; mass = 0.1 * mass; shape = capsule(0.05 m, 0.4 m) }
  }
}
body robot = humanoid22(mass = 60 kg) { position = [0, 0, 0.93] m }
body user  = humanoid22(mass = 70 kg) { position = [0, 1, 0.93] m }

coupling cuff_pelvis { a = robot.pelvis @ [0, 0, 0] m;  b = user.pelvis @ [0, 0, 0] m
                       kp = 150 N/m;  kd = 5 N*s/m }
for l in [l_thigh, r_thigh] { coupling cuff_{l} { a = robot.{l}; b = user.{l}; kp = diag(150, 150, 150) N/m; kd = 5 N*s/m } }

oscillator_type vdp(mu = 1) {
  state x = 2
  state v = 0
  input u
  d x / dt = v
  d v / dt = mu * (1 - x^2) * v - x + u
  output phase = atan2(-v, x)
}
oscillator v1 = vdp { mu = 1000 }

integrator { method = cvode_bdf; rtol = 1e-8; atol = 1e-10 }

experiment walk60 {
  duration = 60 s
  step = 0.5 ms
  record_every = 5 ms
  seed = 1
  record = [robot.base.height, v1.phase, robot.joints.angle]
  fall when robot.base.height < 0.5 m
  metric phase_err = mean(abs(wrap(v1.phase - v1.x))) from 5 s
  sweep speed in [10, 12.5, 30, 100] /s
}
