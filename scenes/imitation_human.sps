# The imitation of Sec. 4.3 against a human walking beside the robot (imitation_human_setup.sps):
# the estimator reads the measured joint angles of a walking body. Same gains and speeds as
# imitation.sps; the other settings by --set (k_h=0/s, k_w=0/s).
#   stylephase run scenes/imitation_human.sps
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
param omega_fast = 12.5 rad/s
import "imitation_human_setup.sps"

experiment imitation_human {
  duration = 50 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pg.phase, pg.omega, user_motion.phase, human_phase.phase, cop.phase, pg_style.w, user_motion.style,
            err.error, robot.base.pos, robot.base.height, robot.pelvis.pos, human.pelvis.pos, human.base.height]
  fall when robot.base.height < 0.5 m || human.base.height < 0.5 m
  metric E_mean = mean(err.error) from 5 s
  metric E_second_style = mean(err.error) from 25 s to 37.5 s
  # The estimator against the human's true phase (model coordinates), after it converged.
  metric est_phase_rmse = rms(wrap(user_motion.phase - model_phase_offset - human_phase.phase)) from 5 s
  # Phase locking of pg to the human's true phase, as imitation.sps measures it.
  metric lock_before = mean(abs(wrap(pg.phase - human_phase.phase))) from 20 s to 25 s
  metric lock_second_style = mean(abs(wrap(pg.phase - human_phase.phase))) from 30 s to 37.5 s
  metric lock_third_style = mean(abs(wrap(pg.phase - human_phase.phase))) from 42.5 s
  metric cop_lock = mean(abs(wrap(cop.phase - pg.phase - cop_offset))) from 20 s
  metric forward = final(robot.base.pos[0])
}
