# Two bodies for the report: a user and an exoskeleton-like second humanoid 0.1 m beside it, each
# held in its zero pose by a PD servo, joined by springs (cuffs) at the thighs and shanks.
# 60 s at 10 ms with both bodies' link positions, CoP and support polygon recorded: the page
# size of a 60 s two-body run (docs/report.md). tests/cli/report_browser.sh opens a 2 s run.
import "../../scenes/bodies/humanoid22.sps"

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}
body user = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8350] m }
body exo = humanoid22(mass = 20 kg, height = 1.58 m) { position = [0, 0.1, 0.8350] m }
for l in [l_hip_pitch, r_hip_pitch, l_knee, r_knee] {
  coupling cuff_{l} { a = user.{l}; b = exo.{l}; kp = 150 N/m; kd = 5 N*s/m }
}
controller user_pd = pd { body = user; joints = all; kp = 2000 N*m/rad; kd = 100 N*m*s/rad }
controller exo_pd = pd { body = exo; joints = all; kp = 700 N*m/rad; kd = 35 N*m*s/rad }

experiment two_bodies {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [user.base.height, user.cop, user.support.polygon, user.support.count,
            user.torque_total, exo.base.height, exo.cop, exo.support.polygon, exo.support.count,
            exo.torque_total, user.pelvis.pos, user.waist_yaw.pos, user.waist_pitch.pos,
            user.head.pos, user.l_hip_yaw.pos, user.l_hip_roll.pos, user.l_hip_pitch.pos,
            user.l_knee.pos, user.l_ankle_pitch.pos, user.l_ankle_roll.pos, user.l_foot.pos,
            user.l_shoulder_pitch.pos, user.l_shoulder_roll.pos, user.l_shoulder_yaw.pos,
            user.l_elbow.pos, user.r_hip_yaw.pos, user.r_hip_roll.pos, user.r_hip_pitch.pos,
            user.r_knee.pos, user.r_ankle_pitch.pos, user.r_ankle_roll.pos, user.r_foot.pos,
            user.r_shoulder_pitch.pos, user.r_shoulder_roll.pos, user.r_shoulder_yaw.pos,
            user.r_elbow.pos, exo.pelvis.pos, exo.waist_yaw.pos, exo.waist_pitch.pos, exo.head.pos,
            exo.l_hip_yaw.pos, exo.l_hip_roll.pos, exo.l_hip_pitch.pos, exo.l_knee.pos,
            exo.l_ankle_pitch.pos, exo.l_ankle_roll.pos, exo.l_foot.pos, exo.l_shoulder_pitch.pos,
            exo.l_shoulder_roll.pos, exo.l_shoulder_yaw.pos, exo.l_elbow.pos, exo.r_hip_yaw.pos,
            exo.r_hip_roll.pos, exo.r_hip_pitch.pos, exo.r_knee.pos, exo.r_ankle_pitch.pos,
            exo.r_ankle_roll.pos, exo.r_foot.pos, exo.r_shoulder_pitch.pos,
            exo.r_shoulder_roll.pos, exo.r_shoulder_yaw.pos, exo.r_elbow.pos]
  metric user_height = mean(user.base.height) from 1 s
}
