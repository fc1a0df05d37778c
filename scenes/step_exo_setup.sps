# The forward-walking user (scenes/step_user.sps, issue 22) wearing the exoskeleton of Sec. 4.4
# (issue 23): a second humanoid22 body `exo` of the same kinematics (22 DOF, 1.58 m, 60 kg,
# Fig. 3), bound to the user by the paper's 11 cuffs (Eq. 19) or, with foot_cuffs = 1, by four
# cuffs per foot at the corners of the foot's upper face, which carry moments as a worn
# exoskeleton's shoe does.
#
# The user's intention is its stepping walker (lipm_walker) at its own speed omega_h, running
# free (k_r = 0: not coupled to any CoP phase, the paper's assisted protocol; alone it is not
# coupled either, because this gait's CoP phase does not lock: docs/walking-forward.md).
#
# The exoskeleton's controller (Fig. 5), exo_mode = 0, "method":
# - the style-phase EM estimator reads the user's measured joint angles through the angle view
#   of the stacked model (scenes/models/step26_stacked.model, learned from the 26 walks of
#   scenes/training/step_styles.txt) and predicts the user's phase dt_pred ahead (Eq. 12);
#   noise as scenes/step_calibrate.sps calibrated it (r = 5 s);
# - the adaptive pattern generator's phase (style_phase_pg, Eq. 6): k_h on the predicted user
#   phase from t_on; k_r on the exoskeleton's own CoP phase (exo_k_r, 0 by default: like the
#   user's, this gait's CoP phase does not lock); the nominal frequency exo_omega = 4.2 rad/s
#   for every user (the exoskeleton is not told the user's speed);
# - Eq. 7's style adaptation K_w = k_w from style_on (the style starts at the training mean);
# - the pattern: the target view of the model at the phase and the style, plus the balance
#   feedback of a stepping walker on the exoskeleton's own body state (exo_walk: ankle and hip
#   strategy, heading, height damping, live foot placement; the difference of its outputs y and
#   pattern): a pattern without feedback does not stay up on this ground, the user's does not
#   either (docs/walking.md);
# - its PD servo Kp = 3000 N m/rad, Kd = 100 N m s/rad.
#
# The controls (exo_mode), everything else equal:
#   1 blind: k_h = 0, K_w = 0: the style stays at the training mean, the phase is the
#     exoskeleton's own (its CoP coupling exo_k_r if any, else its clock);
#   2 fixed clock: also exo_k_r = 0: the pattern at exo_omega from a time-based phase;
#   3 transparent: the whole run, the exoskeleton follows the user's measured joint angles (its
#     PD tracks them, plus an ankle balance on its own base): worn, carrying itself, assisting
#     on no pattern, so that the user's torque with it is the cost of wearing it;
#   4 oracle: after the hand-over the exoskeleton tracks the user's own PD target walker.y (the
#     true phase, style and feedback, which no real exoskeleton knows): the upper bound;
#   5 limp: zero torque (Kp = Kd = 0), a passive exoskeleton hanging on the cuffs.
# Start-up, every mode but transparent alike: until hand_on (20 s) the exoskeleton's PD tracks the user's own
# PD target walker.y (start_copy = 1: a start that exists only in simulation, so that the pair
# gets up and walking; start_copy = 0 follows the user's measured joint angles with an ankle
# balance on the exoskeleton's base instead, which diverged or fell in 15-21 s at striding and
# at 4.6 rad/s: docs/assist-step.md, lever follow_start), then it hands over to its own pattern
# in 3 s; k_h acts from t_on (17 s), when the estimate has locked; the metrics start at 30 s.
# docs/assist-step.md explains the settings and gives the measurements.
import "step_user.sps"
import "style_phase_pg.sps"

param exo_mode = 0
param method = exo_mode < 0.5
param transparent = abs(exo_mode - 3) < 0.5
param oracle = abs(exo_mode - 4) < 0.5
param limp = abs(exo_mode - 5) < 0.5
param k_h = 20 /s
param exo_k_r = 0 /s
param exo_cop_offset = 0 rad
param k_w = 0.5 /s
param dt_pred = 0 ms
param t_on = 17 s                       # k_h acts from here: the estimate has locked (it locks at 17-20 s; the user walks fully from 16 s)
param style_on = 5 s
param hand_on = 20 s                    # the hand-over from following the user to the pattern, over 3 s
param exo_omega = 4.2 rad/s
param exo_kp = 3000 N*m/rad
param exo_kd = 100 N*m*s/rad
param exo_fb = 1                        # scales the exoskeleton's own balance feedback (0: the pattern alone)

# Cuffs (Eq. 19): pelvis, thighs, shanks, upper arms, forearms Kp_cs = 150 N/m, Kd_cs = 5 N s/m,
# feet 3000 N/m and 100 N s/m at one point ahead of the ankle (foot_cuffs = 0, the paper's) or
# at the four corners of the foot's upper face, corner_kp and corner_kd each (foot_cuffs = 1;
# explicit dampers: stiffer corners, or stable dampers, diverged at the ankle roll); `cuff` scales all.
param cuff = 1
param cuff_kp = 150 N/m
param cuff_kd = 5 N*s/m
param foot_cuffs = 0
param foot_kp = 3000 N/m
param foot_kd = 100 N*s/m
param corner_kp = 3000 N/m
param corner_kd = 0 N*s/m
param foot_point = (1 - foot_cuffs) * cuff
param foot_corner = foot_cuffs * cuff

# The model and its phase origin against the walker's phase, calibrated with the user alone by
# scenes/step_calibrate.sps (docs/walking-forward.md) for each family and speed; the metric
# est_err of scenes/step_assist.sps checks it in the assisted setting (docs/assist.md).
param model_file = "models/step26_stacked.model"
param offset_normal = (speed == 0) * 0.158 + (speed == 1) * 0.151 + (speed == 2) * 0.140
param offset_running = (speed == 0) * 0.218 + (speed == 1) * 0.213 + (speed == 2) * 0.206
param offset_striding = (speed == 0) * 0.147 + (speed == 1) * 0.139 + (speed == 2) * 0.127
param model_phase_offset = ((family == 0) * offset_normal + running * offset_running + striding * offset_striding) * (1 rad)

body exo = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop] }

coupling cuff_pelvis { a = exo.pelvis @ [0, 0, 0] m; b = user.pelvis @ [0, 0, 0] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
for (s, sy) in [(l, 1), (r, -1)] {
  coupling cuff_{s}_thigh { a = exo.{s}_hip_pitch @ [0, 0, -0.19] m; b = user.{s}_hip_pitch @ [0, 0, -0.19] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_shank { a = exo.{s}_knee @ [0, 0, -0.19] m; b = user.{s}_knee @ [0, 0, -0.19] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_foot { a = exo.{s}_foot @ [0.07, 0, 0] m; b = user.{s}_foot @ [0.07, 0, 0] m; kp = foot_point * foot_kp; kd = foot_point * foot_kd; damper = stable }
  coupling cuff_{s}_upper_arm { a = exo.{s}_shoulder_yaw @ [0, 0, -0.14] m; b = user.{s}_shoulder_yaw @ [0, 0, -0.14] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  coupling cuff_{s}_forearm { a = exo.{s}_elbow @ [0, 0, -0.16] m; b = user.{s}_elbow @ [0, 0, -0.16] m; kp = cuff * cuff_kp; kd = cuff * cuff_kd; damper = stable }
  # the corners of the foot's upper face, at the ankle's height (scenes/bodies/humanoid22.sps: the
  # sole's x -0.032 and 0.12, y +-0.0275 of the height 1.58 m; z 0, not the sole's -0.039)
  for (c, cx, cy) in [(heel_out, -0.05056, 1), (heel_in, -0.05056, -1), (toe_out, 0.1896, 1), (toe_in, 0.1896, -1)] {
    coupling cuff_{s}_{c} { a = exo.{s}_foot @ [cx, sy * cy * 0.04345, 0] m; b = user.{s}_foot @ [cx, sy * cy * 0.04345, 0] m
                            kp = foot_corner * corner_kp; kd = foot_corner * corner_kd }
  }
}

model user_model = pattern_model { file = model_file; channels = "user.joints.angle" }   # what is measured
model exo_model = pattern_model { file = model_file; channels = "walker.pattern" }        # what is commanded
estimator user_est = style_phase_em { model = user_model; observe = user.joints.angle
                                      q_phi = 0.001 /s; q_omega = 1 /s^3; r = 5 s; forget_time = 0.2 s
                                      error_time = 0 s; rate = 150 Hz; prediction = dt_pred }
estimator exo_cop = cop_phase { signal = exo.cop_heading[1]; omega = exo_omega; cutoff = 8 Hz }

oscillator pg = style_phase_pg {
  omega0 = exo_omega; k_h = method * k_h; k_r = (exo_mode < 1.5) * exo_k_r; t_on = t_on
  offset = model_phase_offset; cop_offset = exo_cop_offset
  observed = user_est.phase_pred; cop = exo_cop.phase
}
style pg_style { model = exo_model; input user_est.style gain k_w = when(t > style_on, method * k_w, 0 /s) }
controller pg_out = pattern { model = exo_model; phase = pg.phase; style = pg_style.w; phase_offset = model_phase_offset }

# The exoskeleton's own stepping walker at the pattern generator's phase: the nominal (normal,
# 4.2 rad/s) gait, its feedback on the exoskeleton's own body state, the user's ramps.
controller exo_walk = lipm_walker {
  body = exo; phase = pg.phase; omega = exo_omega
  step_length = 0.4 m;  step_width = 0.174 m;  pelvis_height = 0.77 m;  max_extension = 0.9995;  double_support = 0.2
  foot_lift = 0.05 m;  swing_end = 0.85;  sway_scale = 0.8
  base_rpy = exo.base.rpy;  base_angvel = exo.base.angvel;  base_linvel = exo.base.linvel;  base_pos = exo.base.pos
  left_foot_quat = exo.l_foot.quat;  right_foot_quat = exo.r_foot.quat;  heading_gain = 0.6
  balance_roll = 2.4876;  balance_roll_rate = 0.3 s;  balance_pitch = 1.3405
  height_damping = 0.08 s;  hip_roll_gain = 1;  hip_pitch_gain = 1;  balance_stance_only = true;  placement_x = 0.1 s
  posture_start = 0 s;  posture_ramp = 1 s
  sway_start = sway_start;  sway_ramp = 3 s
  step_start = step_start; step_ramp = step_ramp
  walk_start = walk_start; walk_ramp = walk_ramp
}
controller exo_method = signal_sum { a = pg_out.y; b = exo_walk.y; c = exo_walk.pattern; size = 22; gain = exo_fb }
param follow_roll = 2.4876
param follow_pitch = 1.3405
controller exo_follow = ankle_balance {
  body = exo; target = user.joints.angle; base_rpy = exo.base.rpy; base_angvel = exo.base.angvel
  balance_roll = follow_roll;  balance_roll_rate = 0.3 s;  balance_pitch = follow_pitch
}
controller exo_after = signal_blend { a = exo_method.y; b = walker.y; size = 22; weight = oracle }
param start_copy = 1                    # 1: the start-up copies the user's own PD target (walker.y); 0: it follows the user's measured angles with an ankle balance
controller exo_start = signal_blend { a = exo_follow.y; b = walker.y; size = 22; weight = start_copy * (1 - transparent) }
controller exo_target = signal_blend { a = exo_start.y; b = exo_after.y; size = 22; start = hand_on + transparent * (1e6 s); ramp = 3 s }
controller exo_pd = pd { body = exo; joints = all; target = exo_target.y; kp = (1 - limp) * exo_kp; kd = (1 - limp) * exo_kd }
