# Measures the learned model's phase origin relative to the walker's oscillator: the robot
# walks with the sinusoidal controller (no hand-over within 12 s), an EM estimator reads the
# walker's joint targets in the model's phase, and the metrics give the mean of cos and sin of
# (model phase - pg.phase); the offset is atan2(off_sin, off_cos), used as
# model_phase_offset in imitation_setup.sps.   stylephase run scenes/measure_phase_offset.sps
param k_h = 0 /s
param k_r = 40 /s
param k_w = 0 /s
param omega_fast = 12.5 rad/s   # unused here (the observation is not coupled)
import "imitation_setup.sps"
estimator robot_est = style_phase_em { model = walk; observe = starter.y
                                       Q = diag(0.001, 0.01); R = 0.2; lambda = 0.7; error_time = 0 s }
experiment probe {
  duration = 12 s
  record_every = 10 ms
  record = [pg.phase, robot_est.phase]
  metric off_cos = mean(cos(robot_est.phase - pg.phase)) from 6 s
  metric off_sin = mean(sin(robot_est.phase - pg.phase)) from 6 s
}
