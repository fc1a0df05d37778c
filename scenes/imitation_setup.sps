# The shared set-up of the in-model imitation experiments of Sec. 4.3 (imitation.sps,
# ablation_no_cop.sps, coupling_sweep.sps): the observed walker is the learned model's own
# output (observed_motion, three training styles), its phase and style estimated online;
# the robot side (robot, ground, pattern generator, PD servo) is imitation_robot.sps. The
# importing scene declares the gains k_h, k_r, k_w and the observed second style's speed
# omega_fast (as `param`) before importing this file and adds the experiment.
import "imitation_robot.sps"

model walk = pattern_model { file = "models/walk26.model" }

# The observed walker (Fig. 7a): three training styles, the second one faster.
estimator observed = observed_motion {
  model = walk
  training_rows = [0, 12, 25]
  omega = [omega_robot, omega_fast, omega_slow]
  switch_at = [25, 37.5] s
  blend = 0.5 s
}
estimator user_motion = style_phase_em { model = walk; observe = observed.y
                                         Q = diag(0.001, 0.01); R = 0.2; lambda = 0.7; error_time = 0 s }
controller err = tracking_error { a = pg_out.y; b = observed.y }
