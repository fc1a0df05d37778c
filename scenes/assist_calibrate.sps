# Measures the two phase offsets of the user-exoskeleton scenes (scenes/user_model.sps), as
# measure_phase_offset.sps does for the imitation: with the CoP coupling off (k_r = 0) the
# exoskeleton's pattern generator follows the user's predicted phase alone, and
#   model_phase_offset = atan2(model_sin, model_cos): the model's phase (an estimator reading
#     the user's intended pattern, the recorded targets) against the user's walker phase;
#   exo_cop_offset = atan2(cop_sin, cop_cos): the exoskeleton's CoP phase against its pattern
#     generator's phase (the exoskeleton body's own lag behind its pattern).
# Without prediction (dt_pred = 0): with it the pattern generator leads the user and the lead
# leaks into the CoP offset (measured -1.466 / -1.591 / -1.656 rad at 0 / 50 / 100 ms).
#   stylephase run scenes/assist_calibrate.sps --set k_r=0/s --set dt_pred=0ms   (tools/assist_experiments.sh does)
import "user_gait_grid.sps"
import "user_model.sps"
param user_sequence = [gait]
param user_switch_at = []
import "exo_setup.sps"
model targets = pattern_model { file = model_file; channels = model_targets }
estimator intent_est = style_phase_em { model = targets; observe = user_intent_rec.y
                                        Q = diag(0.001, 0.01); R = 0.2; lambda = 0.9; error_time = 0 s }
experiment calibrate {
  duration = 40 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pg.phase, exo_cop.phase, user_phase.phase, intent_est.phase]
  fall when user.base.height < 0.5 m || exo.base.height < 0.5 m
  metric model_cos = mean(cos(intent_est.phase - user_phase.phase)) from 5 s
  metric model_sin = mean(sin(intent_est.phase - user_phase.phase)) from 5 s
  metric cop_cos = mean(cos(exo_cop.phase - pg.phase)) from 20 s
  metric cop_sin = mean(sin(exo_cop.phase - pg.phase)) from 20 s
}
