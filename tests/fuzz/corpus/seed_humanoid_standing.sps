# The 22-DOF humanoid standing for 10 s under the paper's PD gains (Kp 2000, Kd 100) and
# ground model, 0.5 ms step: the PD holds the initial (zero) pose.
import "../scenes/bodies/humanoid22.sps"

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

# Soles at z = 0 in the zero pose are at 0.530 H below the pelvis; start 2.4 mm lower, the
# static sinking m g / (8 kp_z).
body robot = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8350] m }

controller robot_pd = pd { body = robot; joints = all; kp = 2000 N*m/rad; kd = 100 N*m*s/rad }

experiment stand {
  duration = 10 s
  step = 0.5 ms
  record_every = 10 ms
  record = [robot.base.height, robot.com, robot.cop, robot.support.margin, robot.torque_total]
  fall when robot.base.height < 0.5 m
}
