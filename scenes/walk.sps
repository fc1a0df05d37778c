# The sinusoidal-pattern walking controller alone (Morimoto et al. 2008; NOTES.md item 9):
# the 22-DOF humanoid on the paper's ground model at 0.5 ms with the paper's PD gains
# (Kp = 2000 N m/rad, Kd = 100 N m s/rad) walks forward for 60 s. The controller phase is an
# oscillator coupled to the CoP phase (k_r). docs/walking.md explains every parameter.
#   stylephase run scenes/walk.sps
import "bodies/humanoid22.sps"

param period = 1.0 s                    # natural period of the walker's oscillator; the CoP coupling
                                        # entrains it: with k_r = 40 the gait cycle is 0.556 s (measured)
param k_r = 40 /s                       # CoP phase coupling (paper Sec. 4.3)
param roll = 3 deg                      # lateral sway amplitude
param lift = 4 deg                      # foot lift
param stride = 2 deg                    # hip pitch swing
param arms = 0 deg                      # shoulder pitch swing
param hip_bias = -10 deg
param knee_bias = 20 deg
param ankle_bias = -10 deg
param lean = 1.5 deg
param elbow = 0 deg
param shoulder_roll = 0 deg
param spread = 4 deg                    # hip roll bias: legs spread apart (wider support)
param cop_offset = 0 rad                # locked phase difference cop.phase - walker.phase
param lift_offset = 3.14159 rad         # lift the leg that the CoP phase says is unloaded
param stride_offset = 0 rad             # phase of the hip swing relative to the lift
param phase0 = 0 rad                    # controller phase at t = 0 (initial condition)
param drop = 0 m                        # initial height of the soles above the ground (initial condition)

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

body robot = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop] }   # soles on the ground

estimator cop = cop_phase { signal = robot.cop_heading[1]; omega = 2 * 3.14159 / period; cutoff = 8 Hz }

controller walker = sine_walker {
  body = robot
  # The controller phase: the walker's own phase oscillator coupled to the CoP phase,
  # dphi/dt = omega + k_r sin(phi_cop - phi - cop_offset).
  cop_phase = cop.phase;  omega = 2 * 3.14159 / period;  k_r = k_r;  cop_offset = cop_offset
  initial_phase = phase0
  roll_amplitude = roll;  lift_amplitude = lift;  step_amplitude = stride;  arm_swing = arms
  hip_pitch_bias = hip_bias;  knee_bias = knee_bias;  ankle_pitch_bias = ankle_bias;  lean = lean
  elbow_bias = elbow;  shoulder_roll_bias = shoulder_roll;  hip_roll_bias = spread;  lift_offset = lift_offset
  stride_offset = stride_offset
  posture_start = 0 s;  posture_ramp = 1 s
  sway_start = 5 s;  sway_ramp = 3 s
  step_start = 10 s; step_ramp = 3 s
  walk_start = 20 s; walk_ramp = 3 s
}
controller robot_pd = pd { body = robot; joints = all; target = walker.y
                           kp = 2000 N*m/rad; kd = 100 N*m*s/rad }

experiment walk60 {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [robot.base.pos, robot.base.height, walker.phase, cop.phase, robot.cop, robot.joints.angle, walker.y]
  fall when robot.base.height < 0.5 m
  metric forward = final(robot.base.pos[0])
  metric lateral = final(robot.base.pos[1])
  metric lock = mean(abs(wrap(cop.phase - walker.phase - cop_offset))) from 30 s
}
