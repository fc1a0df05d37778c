# The simulated user's gait (Sec. 4.4): the recorded walks its intention replays
# (scenes/recordings/user_*.csv, made by tools/record_walks.sh from user_walks.txt), the
# speed omega_h, and the parameters of the gait they were recorded with (scenes/human_walk.sps,
# docs/walking-human.md), which the user's sinusoidal starter and balance feedback use.
# Default: the normal style at omega_h = 4.2 rad/s, the whole run.
param omega_h = 4.2 rad/s
param user_recordings = "recordings/user_normal_42.csv"
param user_sequence = [0]
param user_switch_at = []
param k_r = 8 /s                        # the user's phase coupled to its CoP phase
param cop_offset = -1.547 rad
param roll = 4.934 deg
param lift = 8.4485 deg
param lift_th = 0.10452
param stride = 3.7451 deg
param stride_offset = 1.0816 rad
param lift_offset = 0 rad
param arms = 0 deg
param hip_bias = -10 deg
param knee_bias = 20 deg
param ankle_bias = -10 deg
param lean = 4.4504 deg
param torso = 0 deg
param elbow = 0 deg
param shoulder_roll = 0 deg
param spread = 5.4196 deg
param b_roll = 2.4876
param b_roll_rate = 0.14302 s
param b_pitch = 1.3405
param b_pitch_rate = 0 s
# The pattern model of the exoskeleton's estimator and pattern generator.
param model_file = "models/walk26_stacked.model"
param model_phase_offset = -0.771 rad
