# The simulated user walking alone (issue 12): the 22-DOF humanoid body named `user` tracks the
# sinusoidal walker's pattern with its own PD servo, the paper's "high" user gains
# Kp = 2000 N m/rad, Kd = 10 N m s/rad (NOTES.md item 8; "low": --set kp=800N*m/rad --set
# kd=5N*m*s/rad), on the paper's ground at 0.5 ms. The walker's own oscillator is coupled to
# the user's CoP phase (k_r), as the paper's user "coordinates with the CoP trajectory" when
# walking without the exoskeleton; balance feedback of the pelvis roll and pitch on the ankles
# (the ankle strategy) keeps the slow gait's single support up. Defaults: the normal style at
# omega_h = 4.2 rad/s (measured gait 4.24 rad/s, 1.48 s cycle, about 4 m in 60 s).
# Every gait parameter is a `param`; scenes/training/human_styles.txt lists the shipped styles,
# docs/walking.md ("The simulated user") the levers, docs/walking-human.md the measurements.
#   stylephase run scenes/human_walk.sps
import "bodies/humanoid22.sps"

param omega_h = 4.2 rad/s               # walker's natural frequency (the user's speed omega_h)
param k_r = 4 /s                        # CoP phase coupling of the walker's oscillator
param cop_offset = -1.547 rad           # locked cop.phase - walker.phase (measured with k_r = 0: atan2 of lock_sin, lock_cos)
param kp = 2000 N*m/rad                 # the user's PD servo ("high" gains)
param kd = 10 N*m*s/rad
param roll = 4.934 deg                  # lateral sway amplitude
param lift = 8.4485 deg                 # foot lift
param lift_th = 0.10452                 # lift threshold (double support between lifts)
param stride = 3.7451 deg               # hip pitch swing
param stride_offset = 1.0816 rad        # phase of the hip swing relative to the lift
param lift_offset = 0 rad               # phase of the lift relative to the sway
param arms = 0 deg                      # shoulder pitch swing
param hip_bias = -10 deg
param knee_bias = 20 deg
param ankle_bias = -10 deg
param lean = 4.4504 deg
param torso = 0 deg
param elbow = 0 deg
param shoulder_roll = 0 deg
param spread = 5.4196 deg               # hip roll bias: legs spread apart (wider support)
param b_roll = 2.4876                   # ankle-strategy balance feedback (sine_walker)
param b_roll_rate = 0.14302 s
param b_pitch = 1.3405
param b_pitch_rate = 0 s
param step_ramp = 3 s                   # the stepping ramps in from 10 s over step_ramp
param walk_ramp = 3 s                   # the stride ramps in from 20 s over walk_ramp
param phase0 = 0 rad                    # controller phase at t = 0 (initial condition)
param drop = 0 m                        # initial height of the soles above the ground (initial condition)

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

body user = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop] }

estimator cop = cop_phase { signal = user.cop_heading[1]; omega = omega_h; cutoff = 8 Hz }

controller walker = sine_walker {
  body = user
  cop_phase = cop.phase;  omega = omega_h;  k_r = k_r;  cop_offset = cop_offset
  initial_phase = phase0
  roll_amplitude = roll;  lift_amplitude = lift;  step_amplitude = stride;  arm_swing = arms
  hip_pitch_bias = hip_bias;  knee_bias = knee_bias;  ankle_pitch_bias = ankle_bias;  lean = lean
  torso_pitch_bias = torso
  elbow_bias = elbow;  shoulder_roll_bias = shoulder_roll;  hip_roll_bias = spread
  lift_offset = lift_offset;  stride_offset = stride_offset;  lift_threshold = lift_th
  base_rpy = user.base.rpy;  base_angvel = user.base.angvel
  balance_roll = b_roll;  balance_roll_rate = b_roll_rate
  balance_pitch = b_pitch;  balance_pitch_rate = b_pitch_rate
  posture_start = 0 s;  posture_ramp = 1 s
  sway_start = 5 s;  sway_ramp = 3 s
  step_start = 10 s; step_ramp = step_ramp
  walk_start = 20 s; walk_ramp = walk_ramp
}
controller user_pd = pd { body = user; joints = all; target = walker.y; kp = kp; kd = kd }
controller track = tracking_error { a = user.joints.angle; b = walker.y }

experiment walk60 {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [user.base.pos, user.base.height, user.l_foot.pos, user.r_foot.pos, walker.phase, walker.pattern, cop.phase,
            user.cop, user.joints.angle, walker.y, user.torque_total, track.error]
  fall when user.base.height < 0.5 m
  metric forward = final(user.base.pos[0])
  metric lateral = final(user.base.pos[1])
  metric lock = mean(abs(wrap(cop.phase - walker.phase - cop_offset))) from 30 s
  metric rmse = rms(track.error * sqrt(22)) from 30 s
  metric torque = mean(user.torque_total) from 30 s
  metric x30 = final(user.base.pos[0]) to 30 s
  metric phase30 = final(walker.phase) to 30 s
  metric phase60 = final(walker.phase)
  metric height = min(user.base.height) from 20 s
  metric lock_sin = mean(sin(cop.phase - walker.phase)) from 30 s
  metric lock_cos = mean(cos(cop.phase - walker.phase)) from 30 s
}
