# Ablation of Sec. 4.3 (Fig. 8): the imitation experiment without the phase adaptation to
# the environment, k_r = 0 (k_h = 30 /s, k_w = 100 /s); the paper reports that the robot
# falls over, which the fall rule detects.
#   stylephase run scenes/ablation_no_cop.sps
param k_h = 30 /s
param k_r = 0 /s
param k_w = 100 /s
import "imitation_setup.sps"

experiment ablation_no_cop {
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
}
