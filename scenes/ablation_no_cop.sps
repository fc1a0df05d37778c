# Ablation of Sec. 4.3 (Fig. 8): the imitation experiment without the phase adaptation to
# the environment, k_r = 0 (k_h = 30 /s, k_w = 100 /s); the paper reports that the robot
# falls over, which the fall rule detects.
#   stylephase run scenes/ablation_no_cop.sps
param k_h = 30 /s
param k_r = 0 /s
param k_w = 100 /s
param omega_fast = 16 rad/s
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
}
