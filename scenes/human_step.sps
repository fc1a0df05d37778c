# The simulated user walking forward alone (issue 22): the 22-DOF humanoid body named `user`
# tracks the stepping walker's pattern (lipm_walker: footprints, a LIPM centre of mass over
# the ZMP through them, the legs' inverse kinematics) with its own PD servo, the paper's
# "high" user gains Kp = 2000 N m/rad, Kd = 10 N m s/rad ("low": --set kp=800N*m/rad
# --set kd=5N*m*s/rad), on the paper's ground at 0.5 ms. The walker's oscillator runs free
# (k_r = 0): unlike the paper's user it is not coupled to its CoP phase, whose estimate does not
# lock to this gait (|mean exp(i (cop.phase - walker.phase))| = 0.03 over 30-60 s; coupled at
# k_r = 1-8 /s with the mean offset it falls: docs/walking-forward.md, lever with_cop_coupling).
# The ankle and hip strategies, heading, height damping and foot placement keep it up.
#   stylephase run scenes/human_step.sps
import "step_user.sps"

experiment walk60 {
  duration = 60 s
  step = 0.5 ms
  record_every = 10 ms
  record = [user.base.pos, user.base.height, user.base.rpy, user.l_foot.pos, user.r_foot.pos, user.l_foot.quat, user.r_foot.quat,
            user.l_foot.fz, user.r_foot.fz, user.base.linvel, walker.phase, walker.speed,
            walker.offsets, cop.phase, user.cop, user.joints.angle, walker.y, walker.pattern, user.torque_total, track.error]
  fall when user.base.height < 0.5 m
  metric forward = final(user.base.pos[0])
  metric lateral = final(user.base.pos[1])
  metric t_end = final(user.base.height * 0 + t)
  metric speed = mean(user.base.linvel[0]) from t_ss
  metric rmse = rms(track.error * sqrt(22)) from t_ss
  metric torque = mean(user.torque_total) from t_ss
  metric x30 = final(user.base.pos[0]) to t_ss
  metric phase30 = final(walker.phase) to t_ss
  metric phase60 = final(walker.phase)
  metric height = min(user.base.height) from 20 s
  metric drift = max(abs(user.base.pos[1])) from 10 s
  metric width = mean(abs(user.l_foot.pos[1] - user.r_foot.pos[1])) from t_ss
  metric duty = mean(user.l_foot.fz > 30 N) from t_ss
  metric hip_min = min(user.l_hip_pitch.angle) from t_ss
  metric hip_max = max(user.l_hip_pitch.angle) from t_ss
  metric knee_min = min(user.l_knee.angle) from t_ss
  metric knee_max = max(user.l_knee.angle) from t_ss
  metric ankle_min = min(user.l_ankle_pitch.angle) from t_ss
  metric ankle_max = max(user.l_ankle_pitch.angle) from t_ss
  metric lock_sin = mean(sin(cop.phase - walker.phase)) from t_ss
  metric lock_cos = mean(cos(cop.phase - walker.phase)) from t_ss
}
