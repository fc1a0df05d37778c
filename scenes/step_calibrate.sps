# Calibrates the forward-walking user's pattern model for the exoskeleton's estimator (issue 22):
# the user walks alone (scenes/step_user.sps, one style of scenes/training/step_styles.txt) and
# the style-phase EM estimator of Sec. 3 reads its measured joint angles through the angle view
# of scenes/models/step26_stacked.model, at 150 Hz with the estimator noise the assisted scenes
# use (scenes/exo_setup.sps) but r = 5 s: at r = 0.2-1 s it locks at half the frequency
# (1.9 rad/s on the normal gait at 4.2 rad/s), at 2 s on striding at 4.6 rad/s. The metrics give
# the model's phase origin against the walker's phase, atan2(off_sin, off_cos) (the
# model_phase_offset an exoskeleton scene needs), how tightly it holds (hypot(off_sin, off_cos):
# 1 is a constant offset), and the estimated phase rate against the walker's. tools/step_walk_experiments.sh runs it for the nine family x speed walks.
#   stylephase run scenes/step_calibrate.sps
import "step_user.sps"

param model_file = "models/step26_stacked.model"
param est_q_omega = 1 /s^3
param est_r = 5 s
param est_forget = 0.2 s
model user_model = pattern_model { file = model_file; channels = "user.joints.angle" }
estimator user_est = style_phase_em { model = user_model; observe = user.joints.angle
                                      q_phi = 0.001 /s; q_omega = est_q_omega; r = est_r; forget_time = est_forget
                                      error_time = 0 s; rate = 150 Hz }

experiment calibrate {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [walker.phase, user_est.phase, user_est.omega, user.base.pos]
  fall when user.base.height < 0.5 m
  metric off_cos = mean(cos(user_est.phase - walker.phase)) from 30 s
  metric off_sin = mean(sin(user_est.phase - walker.phase)) from 30 s
  metric omega_est = mean(user_est.omega) from 30 s
  metric forward = final(user.base.pos[0])
}
