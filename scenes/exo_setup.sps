# The user-exoskeleton system of Sec. 4.1 and 4.4 (Figs. 3, 5; issue 13): the simulated user
# (user_setup.sps) wears a full-body exoskeleton robot `exo` of the same kinematics (22 DOF,
# 1.58 m, 60 kg, Fig. 3). The assistance reaches the user only through 11 cuffs (Eq. 19):
# pelvis, thighs, shanks, upper arms and forearms Kp_cs = 150 N/m, Kd_cs = 5 N s/m, feet
# 3000 N/m and 100 N s/m. Both bodies stand on the paper's ground with their own soles: the
# exoskeleton's foot plates and the user's soles start at the same place (the user's foot in
# the exoskeleton's shoe), each with its 8 corner contacts, so the ground reaction splits
# between them by the springs' compression (there is no contact between the two bodies but
# the cuffs).
# The exoskeleton's controller (Fig. 5): the style-phase EM estimator reads the user's
# MEASURED joint angles (noise model below: the paper's or densities) and predicts the
# user's phase dt_pred ahead (Eq. 12); the CoP phase of the exoskeleton's own feet; the
# adaptive pattern generator, Eq. 6 with k_h on the predicted user phase and k_r on the CoP
# phase, and Eq. 7's style adaptation K_w; the exoskeleton's PD servo Kp = 3000, Kd = 100
# tracks the pattern. The estimator observes through the measured-angle channels of the
# stacked model and the pattern generator outputs its target channels (one style space and
# phase origin, docs/learning.md). Like the user, the exoskeleton starts with the sinusoidal
# walker on its pattern generator's phase and is handed over to the pattern at 12-15 s; k_h
# and K_w act from 15 s.
# The importing scene declares the user's gait (user_gaits.sps or its own), model_file,
# model_phase_offset, and may --set the gains below.
import "user_setup.sps"
import "style_phase_pg.sps"

param k_h = 20 /s
param k_r = 40 /s
param k_w = 0.5 /s
param dt_pred = 100 ms
param exo_kp = 3000 N*m/rad
param exo_kd = 100 N*m*s/rad
param cuff = 1                         # scales every cuff's stiffness and damping (0: no assistance)
param cuff_kp = 150 N/m
param cuff_kd = 5 N*s/m
param foot_kp = 3000 N/m
param foot_kd = 100 N*s/m

body exo = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop] }

# The ground under the user's feet: its own soles', or with user_shoe = 1 (the user's feet in
# the exoskeleton's shoes, no ground force on the user's soles: the exoskeleton's soles carry
# both bodies, the foot cuffs bind the user's feet to its foot plates) the exoskeleton's.
controller user_sole_cop = signal_blend { a = user.cop_heading; b = exo.cop_heading; size = 2; weight = user_shoe }
estimator user_cop = cop_phase { signal = user_sole_cop.y[1]; omega = omega_h; cutoff = 8 Hz }

coupling cuff_pelvis { a = exo.pelvis @ [0, 0, 0] m; b = user.pelvis @ [0, 0, 0] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
for s in [l, r] {
  coupling cuff_{s}_thigh { a = exo.{s}_hip_pitch @ [0, 0, -0.19] m; b = user.{s}_hip_pitch @ [0, 0, -0.19] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_shank { a = exo.{s}_knee @ [0, 0, -0.19] m; b = user.{s}_knee @ [0, 0, -0.19] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_foot { a = exo.{s}_foot @ [0.07, 0, 0] m; b = user.{s}_foot @ [0.07, 0, 0] m; kp = cuff * foot_kp; kd = cuff * foot_kd; damper = stable }
  coupling cuff_{s}_upper_arm { a = exo.{s}_shoulder_yaw @ [0, 0, -0.14] m; b = user.{s}_shoulder_yaw @ [0, 0, -0.14] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_forearm { a = exo.{s}_elbow @ [0, 0, -0.16] m; b = user.{s}_elbow @ [0, 0, -0.16] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
}

model user_model = pattern_model { file = model_file; channels = model_angles }          # what is measured
model exo_model = pattern_model { file = model_file; channels = model_targets }           # what is commanded

# The estimator's noise model. est_paper = 1: the paper's Q = diag(0.001, 0.01), R = 0.2 I,
# lambda = 0.9, per step of the 150 Hz estimator (as densities: q_phi = 0.001 * 150 /s,
# q_omega = 0.01 * 150^3 /s^3, r = 0.2 / 150 s, forget_time = (1/150 s) / -ln(0.9), docs/estimation.md):
# its omega moves so fast that on the running user it is pinned at omega_min (est. phase RMSE
# 1.45 rad on the user alone, docs/assist.md). est_paper = 0 (default): densities q_phi = 0.001 /s,
# q_omega = 1 /s^3, r = 0.2 s, forget_time = 0.2 s (RMSE 0.05 rad on all three patterns).
param est_paper = 0
param est_q_phi = est_paper * (0.15 /s) + (1 - est_paper) * (0.001 /s)
param est_q_omega = est_paper * (33750 /s^3) + (1 - est_paper) * (1 /s^3)
param est_r = est_paper * (0.2 s / 150) + (1 - est_paper) * (0.2 s)
param est_forget = est_paper * (1 s / 150 / 0.1053605) + (1 - est_paper) * (0.2 s)
estimator user_est = style_phase_em { model = user_model; observe = user.joints.angle
                                      q_phi = est_q_phi; q_omega = est_q_omega; r = est_r; forget_time = est_forget
                                      error_time = 0 s; rate = 150 Hz; prediction = dt_pred }
estimator exo_cop = cop_phase { signal = exo.cop_heading[1]; omega = omega_h; cutoff = 8 Hz }

oscillator pg = style_phase_pg {
  omega0 = omega_h; k_h = k_h; k_r = k_r; t_on = 15 s
  offset = model_phase_offset; cop_offset = exo_cop_offset
  observed = user_est.phase_pred; cop = exo_cop.phase
}
param style_on = 5 s                    # the style adapts from here, so that it has converged by the hand-over (12-15 s)
style pg_style { model = exo_model; input user_est.style gain k_w = when(t > style_on, k_w, 0 /s) }
controller pg_out = pattern { model = exo_model; phase = pg.phase; style = pg_style.w; phase_offset = model_phase_offset }
controller exo_starter = sine_walker {
  body = exo; phase = pg.phase
  roll_amplitude = roll;  lift_amplitude = lift;  step_amplitude = stride;  arm_swing = arms
  hip_pitch_bias = hip_bias;  knee_bias = knee_bias;  ankle_pitch_bias = ankle_bias;  lean = lean
  torso_pitch_bias = torso
  elbow_bias = elbow;  shoulder_roll_bias = shoulder_roll;  hip_roll_bias = spread
  lift_offset = lift_offset;  stride_offset = stride_offset;  lift_threshold = lift_th
  sway_start = 1 s; step_start = 4 s; walk_start = 8 s
}
controller exo_handover = signal_blend { a = exo_starter.pattern; b = pg_out.y; size = 22; start = 12 s; ramp = 3 s }
# The exoskeleton balances on its own feet as the user does (ankle strategy, balance.h), with the
# user's gait gains scaled by the two servos' stiffness ratio 2000/3000 (the same feedback
# torque per radian of lean): at the user's gains (exo_balance = 1) the exoskeleton's ankle roll
# diverged at 41.5 s in 4 of the 5 initial conditions of Fig. 12a run (striding); at 2/3 see
# docs/assist-results.md (10 initial conditions);
# exo_balance = 0 leaves it out.
param exo_balance = 0.6667
controller exo_bal = ankle_balance {
  body = exo; target = exo_handover.y; base_rpy = exo.base.rpy; base_angvel = exo.base.angvel
  balance_roll = exo_balance * b_roll;  balance_roll_rate = exo_balance * b_roll_rate
  balance_pitch = exo_balance * b_pitch;  balance_pitch_rate = exo_balance * b_pitch_rate
  start = 1 s; ramp = 3 s
}
# exo_oracle = 1 (a bound, not a controller): the exoskeleton tracks the user's own target
# (user_balance.y, which no real exoskeleton knows) instead of its pattern generator's.
param exo_oracle = 0
controller exo_target = signal_blend { a = exo_bal.y; b = user_balance.y; size = 22; weight = exo_oracle }
controller exo_pd = pd { body = exo; joints = all; target = exo_target.y; kp = exo_kp; kd = exo_kd }
controller user_track = tracking_error { a = user_balance.y; b = user.joints.angle }
