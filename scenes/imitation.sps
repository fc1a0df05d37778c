# The imitation experiment of Sec. 4.3 (Figs. 7, 9, 10): the humanoid's adaptive pattern
# generator follows an observed motion that switches between three styles at 25 s and
# 37.5 s. The observed walker's style and phase are estimated online from its joint angles
# (style_phase_em, Q = diag(0.001, 0.01), R = 0.2 I, lambda = 0.7); the pattern generator's
# phase is coupled to the estimated phase (k_h) and to the CoP phase (k_r), its style adapted
# to the estimated style (k_w). PD Kp = 2000 N m/rad, Kd = 100 N m s/rad. Set-up in
# imitation_setup.sps. The three settings of Fig. 7b-d:
#   stylephase run scenes/imitation.sps --set k_h=0/s  --set k_w=100/s
#   stylephase run scenes/imitation.sps --set k_h=30/s --set k_w=0/s
#   stylephase run scenes/imitation.sps                 # (30, 40, 100): the README's main command
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
import "imitation_setup.sps"

experiment imitation {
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
