# The simulated user walking alone (issue 12, Sec. 4.4; user_setup.sps): the intention replays
# recorded walks at omega_h and the user tracks it with its PD servo, its phase coupled to its
# CoP phase. The normal style at 4.2 rad/s with high gains (Kp 2000, Kd 10) by default; other
# gaits (user_gait_grid.sps) and the paper's low-gain user:
#   stylephase run scenes/user_alone.sps --no-sweep --set family=1 --set speed=2 --set user_low=1
# Without --no-sweep it runs the grid of Fig. 17's denominators: every gait (3 families x 3
# speeds) with both gains, 18 points (docs/batch.md: -j, job arrays). The metrics: mean total
# |u| (the torque ratio's denominator, high gains), the tracking of Fig. 15, the gait.
import "user_gait_grid.sps"
param user_sequence = [gait]
param user_switch_at = []
import "user_setup.sps"
estimator user_cop = cop_phase { signal = user.cop_heading[1]; omega = omega_h; cutoff = 8 Hz }

controller user_track = tracking_error { a = user_balance.y; b = user.joints.angle }

experiment user_alone {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [user.base.pos, user.base.height, user_phase.phase, user_cop.phase, user.cop, user_intent.y,
            user.joints.angle, user.joints.torque, user.torque_total, user_track.error]
  fall when user.base.height < 0.5 m
  metric forward = final(user.base.pos[0])
  metric lateral = final(user.base.pos[1])
  metric speed = mean(user.base.linvel[0]) from 20 s
  # joint tracking: rms over joints (E(t) x sqrt(D) is the joint-vector norm; E is |a - b| / D)
  metric tracking_rmse = rms(user_track.error * 22 / sqrt(22)) from 20 s
  metric torque_mean = mean(user.torque_total) from 20 s
  metric cop_lock = mean(abs(wrap(user_cop.phase - user_phase.phase - user_cop_offset))) from 20 s
  sweep family in [0, 1, 2]
  sweep speed in [0, 1, 2]
  sweep user_low in [0, 1]
}
