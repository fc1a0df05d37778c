# Fig. 17 (Sec. 4.4; issue 13): the user's joint torque with the exoskeleton's assistance
# against the prediction time of the user's phase, over every user pattern (normal, running,
# striding), speed (3.9, 4.2, 4.6 rad/s) and user gain (high, low): 3 x 3 x 2 x 6 = 108 points,
# each 60 s of one gait (user_gait_grid.sps), run through the batch machinery (-j N, resumable,
# Slurm job arrays: docs/batch.md). Ratio = mean total |u| of the assisted user / the same
# pattern walked alone with high gains (scenes/user_alone.sps's grid); tools/assist_experiments.sh
# runs both and writes docs/assist-results.md.
#   stylephase run scenes/assist_fig17.sps -o runs/fig17 -j 2
import "user_gait_grid.sps"
import "user_model.sps"
param user_sequence = [gait]
param user_switch_at = []
import "exo_setup.sps"

experiment fig17 {
  duration = 60 s
  step = 0.5 ms
  record_every = 50 ms
  record = [pg.phase, user_phase.phase, user_est.phase, user.base.pos, exo.base.pos, user.torque_total, exo.torque_total]
  fall when user.base.height < 0.5 m || exo.base.height < 0.5 m
  metric user_torque = mean(user.torque_total) from 20 s
  metric exo_torque = mean(exo.torque_total) from 20 s
  metric tracking_rmse = rms(user_track.error * 22 / sqrt(22)) from 20 s
  metric est_phase_rmse = rms(wrap(user_est.phase - model_phase_offset - user_phase.phase)) from 20 s
  metric forward = final(user.base.pos[0])
  sweep family in [0, 1, 2]
  sweep speed in [0, 1, 2]
  sweep user_low in [0, 1]
  sweep dt_pred in [0, 25, 50, 75, 100, 150] ms
}
