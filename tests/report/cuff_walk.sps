# The user and the exoskeleton of scenes/assist_fig12a.sps walking for a few seconds, with the
# orientation of the thigh, shank and upper-arm links recorded as well as every link's
# position: tests/report/check_report.mjs compares where the replay puts those cuffs from the
# positions alone (its estimate of the links' rotation) with where the recorded orientation
# puts them; and draws the exoskeleton's ground forces. tests/cli/report_browser.sh runs it.
import "../../scenes/user_gait_grid.sps"
import "../../scenes/user_model.sps"
param user_sequence = [1, 4, 7]
param user_switch_at = [20, 40] s
import "../../scenes/exo_setup.sps"

experiment cuff_walk {
  duration = 6 s
  step = 0.5 ms
  record_every = 10 ms
  record = [pg.phase, user_phase.phase, user.base.height, exo.base.height, cuff_l_thigh.force, cuff_r_shank.force,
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
            user.l_hip_pitch.quat, user.r_hip_pitch.quat, user.l_knee.quat, user.r_knee.quat,
            user.l_shoulder_yaw.quat, user.r_shoulder_yaw.quat,
            exo.l_hip_pitch.quat, exo.r_hip_pitch.quat, exo.l_knee.quat, exo.r_knee.quat,
            exo.l_shoulder_yaw.quat, exo.r_shoulder_yaw.quat,
            user.l_foot.quat, user.r_foot.quat, exo.l_foot.quat, exo.r_foot.quat, user.cop, exo.cop,
            exo.l_foot.force, exo.l_foot.cop, exo.r_foot.force, exo.r_foot.cop]
  fall when user.base.height < 0.5 m || exo.base.height < 0.5 m
}
