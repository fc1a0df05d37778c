# The imitation of Sec. 4.3 against a human walking beside the robot (beyond the paper): the
# human is its own body on its own patch of the same ground, 1.5 m to the robot's left, with
# no coupling to the robot. It starts with the sinusoidal walker (as the robot does) and from
# 12-15 s walks by tracking the recorded test walks (scenes/recordings/test_{a,b,c}.csv,
# targets), switched at 25 s and 37.5 s; its phase is an oscillator coupled to its own CoP
# phase, as the walker's is. The estimator reads the human's MEASURED joint angles (with its
# PD servo's sag and lag). The robot side is imitation_robot.sps; the importing scene declares
# k_h, k_r, k_w and omega_fast.
import "imitation_robot.sps"

# The stacked model (scenes/models/walk26_stacked.model: the training walks' targets and
# measured angles, one style space and phase origin): the pattern generator outputs its target
# channels, the estimator observes its measured-angle channels, as the human's angles are.
model walk = pattern_model { file = "models/walk26_stacked.model"; channels = "walker.y" }
model walk_measured = pattern_model { file = "models/walk26_stacked.model"; channels = "robot.joints.angle" }

param blend = 0.5 s
body human = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 1.5 m, 0.8374 m + drop] }
estimator human_cop = cop_phase { signal = human.cop_heading[1]; omega = omega_robot; cutoff = 8 Hz }
oscillator human_phase = phase {
  omega = schedule step { 0 s: omega_robot, 25 s: omega_fast, 37.5 s: omega_slow }
  input human_cop.phase gain k_r_human = 40 /s
}
controller intent_rec = recorded_pattern {
  recordings = "recordings/test_a.csv, recordings/test_b.csv, recordings/test_c.csv"
  phase = human_phase.phase; from = 30 s
  sequence = [0, 1, 2]; switch_at = [25, 37.5] s; blend = blend
}
controller human_starter = sine_walker {
  body = human; phase = human_phase.phase
  roll_amplitude = 3 deg; lift_amplitude = 4 deg; step_amplitude = 2 deg; lift_offset = 3.14159 rad
  hip_pitch_bias = -10 deg; knee_bias = 20 deg; ankle_pitch_bias = -10 deg; lean = 1.5 deg
  hip_roll_bias = 4 deg
  sway_start = 1 s; step_start = 4 s; walk_start = 8 s
}
controller intent = signal_blend { a = human_starter.y; b = intent_rec.y; size = 22; start = 12 s; ramp = 3 s }
controller human_pd = pd { body = human; joints = all; target = intent.y
                           kp = 2000 N*m/rad; kd = 100 N*m*s/rad }

estimator user_motion = style_phase_em { model = walk_measured; observe = human.joints.angle
                                         Q = diag(0.001, 0.01); R = 0.2; lambda = 0.7; error_time = 0 s }
controller err = tracking_error { a = pg_out.y; b = human.joints.angle }
