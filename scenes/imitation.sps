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
# Our extension, the pattern generator's natural frequency adapted by the observation term
# (imitation_setup.sps; it removes Eq. 6's locked offset in the faster second style):
#   stylephase run scenes/imitation.sps --set adapt_omega=0.2/s
param k_h = 30 /s
param k_r = 40 /s
param k_w = 100 /s
param omega_fast = 12.5 rad/s
import "imitation_setup.sps"

experiment imitation {
  duration = 50 s
  step = 0.5 ms
  record_every = 10 ms
  # Fig. 9 (phases), Fig. 10 (styles), Fig. 11 (E(t)), the gait.
  record = [pg.phase, pg.omega, user_motion.phase, observed.phase, cop.phase, pg_style.w, user_motion.style,
            observed.style, err.error, robot.base.pos, robot.base.height,
            # link origins for the report's 3D replay
            robot.pelvis.pos, robot.waist_yaw.pos, robot.waist_pitch.pos, robot.head.pos,
            robot.l_hip_yaw.pos, robot.l_hip_roll.pos, robot.l_hip_pitch.pos, robot.l_knee.pos,
            robot.l_ankle_pitch.pos, robot.l_ankle_roll.pos, robot.l_foot.pos,
            robot.l_shoulder_pitch.pos, robot.l_shoulder_roll.pos, robot.l_shoulder_yaw.pos,
            robot.l_elbow.pos, robot.r_hip_yaw.pos, robot.r_hip_roll.pos, robot.r_hip_pitch.pos,
            robot.r_knee.pos, robot.r_ankle_pitch.pos, robot.r_ankle_roll.pos, robot.r_foot.pos,
            robot.r_shoulder_pitch.pos, robot.r_shoulder_roll.pos, robot.r_shoulder_yaw.pos,
            robot.r_elbow.pos]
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
  # The estimator against the observed walker's true phase (model coordinates), as
  # imitation_recorded.sps and imitation_human.sps measure it.
  metric est_phase_rmse = rms(wrap(user_motion.phase - observed.phase)) from 5 s
  metric forward = final(robot.base.pos[0])
  metric speed = mean(robot.base.linvel[0]) from 20 s
}
