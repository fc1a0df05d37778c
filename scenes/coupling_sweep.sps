# The coupling sweep of Sec. 4.3 (Fig. 11): E(t) = |y - y_h| / D for k_h in {10, 12.5, 30,
# 100} /s with k_r = 40 /s, k_w = 100 /s, continued to larger k_h to find the smallest at
# which the robot falls (the paper: 250 /s). Each point's metrics.json holds E_mean.
#   stylephase run scenes/coupling_sweep.sps
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
param omega_fast = 12.5 rad/s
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
  metric E_second_style = mean(err.error) from 25 s to 37.5 s
  # Phase locking to the observation: |pg - observed| (true phase of the observed walker) and
  # |pg - user_motion| (its online estimate, what pg is coupled to), from 5 s after the coupling
  # starts (15 s) and after each switch (25 s, 37.5 s) to the next.
  metric lock_before = mean(abs(wrap(pg.phase + model_phase_offset - observed.phase))) from 20 s to 25 s
  metric lock_second_style = mean(abs(wrap(pg.phase + model_phase_offset - observed.phase))) from 30 s to 37.5 s
  metric lock_third_style = mean(abs(wrap(pg.phase + model_phase_offset - observed.phase))) from 42.5 s
  metric lock_est_before = mean(abs(wrap(pg.phase + model_phase_offset - user_motion.phase))) from 20 s to 25 s
  metric lock_est_second_style = mean(abs(wrap(pg.phase + model_phase_offset - user_motion.phase))) from 30 s to 37.5 s
  metric lock_est_third_style = mean(abs(wrap(pg.phase + model_phase_offset - user_motion.phase))) from 42.5 s
  metric cop_lock = mean(abs(wrap(cop.phase - pg.phase - cop_offset))) from 20 s
  metric forward = final(robot.base.pos[0])
  metric speed = mean(robot.base.linvel[0]) from 20 s
  sweep k_h in [10, 12.5, 30, 100, 150, 200, 250, 300, 500, 1000] /s
}
