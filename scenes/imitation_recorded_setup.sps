# The imitation of Sec. 4.3 against recorded motion (Fig. 2b): the observation is the
# recorded joint angles of three simulated test walks that were not used for training
# (scenes/recordings/test_{a,b,c}.csv, made by tools/record_walks.sh from
# scenes/recordings/imitation_tests.txt), replayed at the observed speeds and switched at 25 s
# and 37.5 s. Their phase is the human's true phase (`human_phase`, in the walker's
# coordinates; model phase = human_phase + model_phase_offset). The recorded angles are shown
# on a human body whose base is fixed in the air beside the robot (it tracks them with a stiff
# PD; nothing reads it). The robot side is imitation_robot.sps; the importing scene declares
# k_h, k_r, k_w and omega_fast.
import "imitation_robot.sps"

model walk = pattern_model { file = "models/walk26.model" }

param blend = 0.5 s                    # smooth switch between two recordings
# What was recorded: the test walks' joint targets "walker.y" (recorded as the training data
# were, docs/results-walking.md) or their measured angles "robot.joints.angle" (with the PD
# servo's sag and lag, which the model learned from targets does not contain: the harder case).
param recorded_columns = "walker.y"
oscillator human_phase = phase {
  omega = schedule step { 0 s: omega_robot, 25 s: omega_fast, 37.5 s: omega_slow }
}
controller observed = recorded_pattern {
  recordings = "recordings/test_a.csv, recordings/test_b.csv, recordings/test_c.csv"
  phase = human_phase.phase; columns = recorded_columns; from = 30 s
  sequence = [0, 1, 2]; switch_at = [25, 37.5] s; blend = blend
}

estimator user_motion = style_phase_em { model = walk; observe = observed.y
                                         Q = diag(0.001, 0.01); R = 0.2; lambda = 0.7; error_time = 0 s }
controller err = tracking_error { a = pg_out.y; b = observed.y }

body human = humanoid22(mass = 60 kg, height = 1.58 m) { fixed_base = true; position = [0, 1.2 m, 1.0 m] }
controller human_pd = pd { body = human; joints = all; target = observed.y
                           kp = 2000 N*m/rad; kd = 100 N*m*s/rad }
