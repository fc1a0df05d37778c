# The simulated user of Sec. 4.4 (issue 12): a 22-DOF human body (the humanoid22 segment model, 1.58 m and 60 kg "like the robot", Fig. 3)
# that walks by tracking its *intended* joint pattern with its own PD servo. The intention is
# taken from recorded walks (scenes/recordings/, tools/record_walks.sh), not from the learned
# model: a `recorded_pattern` node replays a sequence of recordings (user_sequence, switched at
# user_switch_at and blended over user_blend) at the phase of `user_phase`, an oscillator at the
# user's speed omega_h coupled to the user's own CoP phase ("without the exoskeleton robot,
# coordination with the CoP trajectory is implemented for the user model to stabilize
# walking"). The user starts from standing with the sinusoidal walker on the same phase and
# is handed over to the recordings at 12-15 s (as the imitation's robot is).
# The importing scene declares the gait (user_gait_grid.sps: omega_h, the CoP coupling user_k_r
# and user_cop_offset, the sinusoidal walker's and balance parameters of the gait the
# recordings were made with, as scenes/human_walk.sps names them, and user_recordings) and
# user_sequence, user_switch_at (which recordings, when), and the estimator user_cop, then
# adds the rest.
import "bodies/humanoid22.sps"

param user_low = 0                     # the user's PD gains: 0 "high" Kp 2000, Kd 10; 1 "low" Kp 800, Kd 5 (NOTES.md item 8)
param user_kp = (user_low > 0.5) * (800 N*m/rad) + (user_low < 0.5) * (2000 N*m/rad)
param user_kd = (user_low > 0.5) * (5 N*m*s/rad) + (user_low < 0.5) * (10 N*m*s/rad)
param user_blend = 1 s
param drop = 0 m                       # initial height of the soles above the ground (initial condition)
param user_shoe = 0                    # 1: the user stands in the exoskeleton's shoes: no ground force on its soles (exo_setup.sps)

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}
body user = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop]; ground_contact = user_shoe < 0.5 }

# user_cop, the CoP phase of the ground under the user's feet, is the importer's: its own
# soles' (user_alone.sps) or, in the exoskeleton's shoes, the exoskeleton's (exo_setup.sps).
oscillator user_phase = phase {
  omega = omega_h
  input user_cop.phase gain k_r_user = user_k_r offset user_cop_offset
}
controller user_intent_rec = recorded_pattern {
  recordings = user_recordings; phase = user_phase.phase; columns = "walker.pattern"; from = 30 s
  sequence = user_sequence; switch_at = user_switch_at; blend = user_blend
}
controller user_starter = sine_walker {
  body = user; phase = user_phase.phase
  roll_amplitude = roll;  lift_amplitude = lift;  step_amplitude = stride;  arm_swing = arms
  hip_pitch_bias = hip_bias;  knee_bias = knee_bias;  ankle_pitch_bias = ankle_bias;  lean = lean
  torso_pitch_bias = torso
  elbow_bias = elbow;  shoulder_roll_bias = shoulder_roll;  hip_roll_bias = spread
  lift_offset = lift_offset;  stride_offset = stride_offset;  lift_threshold = lift_th
  sway_start = 1 s; step_start = 4 s; walk_start = 8 s
}
controller user_intent = signal_blend { a = user_starter.pattern; b = user_intent_rec.y; size = 22; start = 12 s; ramp = 3 s }
# The user balances as the walker that made the recordings did (ankle strategy, balance.h).
controller user_balance = ankle_balance {
  body = user; target = user_intent.y; base_rpy = user.base.rpy; base_angvel = user.base.angvel
  balance_roll = b_roll;  balance_roll_rate = b_roll_rate;  balance_pitch = b_pitch;  balance_pitch_rate = b_pitch_rate
  start = 1 s; ramp = 3 s
}
controller user_pd = pd { body = user; joints = all; target = user_balance.y; kp = user_kp; kd = user_kd }
