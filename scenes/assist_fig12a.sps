# Fig. 12a (Sec. 4.4; issue 13): the non-stationary user (normal -> running -> striding at
# 20 s and 40 s) walks with the exoskeleton, whose pattern generator follows the user's phase
# predicted dt_pred = 100 ms ahead (k_h = 20), its own CoP phase (k_r = 40) and the user's
# style (K_w = 0.5). Figs. 13 and 14: the exoskeleton's style; the phases of the pattern
# generator, the CoP, the user now and predicted. The ablations of Fig. 12b, c:
#   stylephase run scenes/assist_fig12a.sps --set k_r=0/s      # without CoP adaptation
#   stylephase run scenes/assist_fig12a.sps --set k_w=0/s      # without style adaptation
import "user_gait_grid.sps"
import "user_model.sps"
# normal -> running -> striding at 20 s and 40 s, all at 4.2 rad/s (the starter walks the first)
param user_sequence = [1, 4, 7]
param user_switch_at = [20, 40] s
import "exo_setup.sps"

experiment fig12a {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pg.phase, pg.omega, exo_cop.phase, user_est.phase, user_est.phase_pred, user_phase.phase, user_cop.phase,
            pg_style.w, user_est.style, user.base.pos, user.base.height, exo.base.pos, exo.base.height,
            user.torque_total, exo.torque_total, user_track.error,
            cuff_pelvis.force, cuff_l_thigh.force, cuff_r_thigh.force, cuff_l_shank.force, cuff_r_shank.force,
            cuff_l_foot.force, cuff_r_foot.force, cuff_l_upper_arm.force, cuff_r_upper_arm.force,
            cuff_l_forearm.force, cuff_r_forearm.force,
            # link origins, feet and CoP for the report's 3D replay of both bodies
            user.pelvis.pos, user.waist_yaw.pos, user.waist_pitch.pos, user.head.pos, user.l_hip_yaw.pos, user.l_hip_roll.pos,
            user.l_hip_pitch.pos, user.l_knee.pos, user.l_ankle_pitch.pos, user.l_ankle_roll.pos, user.l_foot.pos, user.l_shoulder_pitch.pos,
            user.l_shoulder_roll.pos, user.l_shoulder_yaw.pos, user.l_elbow.pos, user.r_hip_yaw.pos, user.r_hip_roll.pos, user.r_hip_pitch.pos,
            user.r_knee.pos, user.r_ankle_pitch.pos, user.r_ankle_roll.pos, user.r_foot.pos, user.r_shoulder_pitch.pos, user.r_shoulder_roll.pos,
            user.r_shoulder_yaw.pos, user.r_elbow.pos,
            exo.pelvis.pos, exo.waist_yaw.pos, exo.waist_pitch.pos, exo.head.pos, exo.l_hip_yaw.pos, exo.l_hip_roll.pos,
            exo.l_hip_pitch.pos, exo.l_knee.pos, exo.l_ankle_pitch.pos, exo.l_ankle_roll.pos, exo.l_foot.pos, exo.l_shoulder_pitch.pos,
            exo.l_shoulder_roll.pos, exo.l_shoulder_yaw.pos, exo.l_elbow.pos, exo.r_hip_yaw.pos, exo.r_hip_roll.pos, exo.r_hip_pitch.pos,
            exo.r_knee.pos, exo.r_ankle_pitch.pos, exo.r_ankle_roll.pos, exo.r_foot.pos, exo.r_shoulder_pitch.pos, exo.r_shoulder_roll.pos,
            exo.r_shoulder_yaw.pos, exo.r_elbow.pos,
            user.l_foot.quat, user.r_foot.quat, exo.l_foot.quat, exo.r_foot.quat, user.cop, exo.cop]
  fall when user.base.height < 0.5 m || exo.base.height < 0.5 m
  metric user_torque = mean(user.torque_total) from 20 s
  metric exo_torque = mean(exo.torque_total) from 20 s
  metric tracking_rmse = rms(user_track.error * 22 / sqrt(22)) from 20 s
  metric est_phase_rmse = rms(wrap(user_est.phase - model_phase_offset - user_phase.phase)) from 20 s
  metric lock_user = mean(abs(wrap(pg.phase - user_phase.phase))) from 20 s
  metric cop_lock = mean(abs(wrap(exo_cop.phase - pg.phase - exo_cop_offset))) from 20 s
  metric forward = final(user.base.pos[0])
}
