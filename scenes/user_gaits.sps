# The user's gait: which recorded walks its intention replays, at what speed, and the
# sinusoidal starter's gait (the one the recordings were made with). PROTOTYPE: the robot's
# fast gait of walk.sps (11.31 rad/s) and its test walks, until the slow human gaits exist.
param omega_h = 11.31 rad/s
param user_recordings = "recordings/test_a.csv, recordings/test_b.csv, recordings/test_c.csv"
param user_sequence = [0, 1, 2]
param user_switch_at = [20, 40] s
param starter_roll = 3 deg
param starter_lift = 4 deg
param starter_stride = 2 deg
param starter_lift_offset = 3.14159 rad
param model_file = "models/walk26_stacked.model"
param model_phase_offset = -0.771 rad
