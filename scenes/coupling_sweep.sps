# The coupling sweep of Sec. 4.3 (Fig. 11): E(t) = |y - y_h| / D for k_h in {10, 12.5, 30,
# 100} /s with k_r = 40 /s, k_w = 100 /s, continued to larger k_h to find the smallest at
# which the robot falls (the paper: 250 /s). Each point's metrics.json holds E_mean.
#   stylephase run scenes/coupling_sweep.sps
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
import "imitation_setup.sps"

experiment coupling_sweep {
  duration = 50 s
  step = 0.5 ms
  record_every = 10 ms
  # Fig. 9 (phases), Fig. 10 (styles), Fig. 11 (E(t)), the gait.
  record = [pg.phase, user_motion.phase, observed.phase, cop.phase, pg_style.w, user_motion.style,
            observed.style, err.error, robot.base.pos, robot.base.height]
  fall when robot.base.height < 0.5 m
  metric E_mean = mean(err.error) from 5 s
  metric phase_diff_after_first = mean(abs(wrap(pg.phase + model_phase_offset - user_motion.phase))) from 30 s to 37.5 s
  metric phase_diff_after_second = mean(abs(wrap(pg.phase + model_phase_offset - user_motion.phase))) from 42.5 s
  metric forward = final(robot.base.pos[0])
  sweep k_h in [10, 12.5, 30, 100, 150, 200, 250, 300] /s
}
