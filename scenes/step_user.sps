# The forward-walking user (issue 22), shared by scenes/human_step.sps (walking alone, the
# measured tables) and scenes/step_calibrate.sps (the pattern model's phase offset): the 22-DOF
# humanoid body named `user` tracks the stepping walker's pattern (lipm_walker: footprints, a LIPM
# centre of mass over the ZMP through them, the legs' inverse kinematics) with its own PD servo,
# the paper's "high" user gains by default, on the paper's ground. docs/walking.md
# ("lipm_walker") explains every parameter; scenes/training/step_styles.txt lists the styles.
import "bodies/humanoid22.sps"

# family and speed select one of the nine styles of scenes/training/step_styles.txt (family 0
# normal, 1 running, 2 striding; speed 0, 1, 2: the paper's 3.9, 4.2, 4.6 rad/s), so that a sweep
# can run them (scenes/step_assist.sps); the defaults are normal_4.2, and every parameter below
# can still be --set on its own. user_low = 1: the paper's "low" user gains (Kp 800, Kd 5).
param family = 0
param speed = 1
param user_low = 0
param user_shoe = 0                     # 1: the user's feet in the exoskeleton's shoes, no ground force on its soles (step_exo_setup.sps)
param running = family == 1
param striding = family == 2
param omega_h = (speed == 0) * (3.9 rad/s) + (speed == 1) * (4.2 rad/s) + (speed == 2) * (4.6 rad/s)   # walker's natural frequency (the user's speed omega_h)
param k_r = 0 /s                        # CoP phase coupling of the walker's oscillator
param cop_offset = 0 rad                # locked cop.phase - walker.phase
param kp = (user_low < 0.5) * (2000 N*m/rad) + (user_low > 0.5) * (800 N*m/rad)   # the user's PD servo ("high" gains)
param kd = (user_low < 0.5) * (10 N*m*s/rad) + (user_low > 0.5) * (5 N*m*s/rad)
param step = (1 - striding) * (0.4 m) + striding * (0.44 m)   # step length (footprint to footprint)
param width = 0.174 m                   # step width (ankle to ankle)
param hip_h = (family == 0) * (0.77 m) + running * (0.72 m) + striding * (0.75 m)   # hip joints above the ground
param com_h = 0 m                       # LIPM height (0: hip_h + 0.07 m)
param ext = 0.9995                       # largest hip-ankle distance / straight leg
param ds = (1 - running) * 0.2 + running * 0.18   # double support, fraction of the cycle (each)
param swing_end = 0.85                  # share of the swing with forward foot motion
param lift = (1 - running) * (0.05 m) + running * (0.07 m)   # swing foot apex
param zmp_shift = 0.04 m
param zmp_inset = 0 m
param sway = (1 - running) * 0.8 + running * 0.75   # lateral CoM motion scale
param com_off = running * (0.03 m)
param pelvis_pitch = 0 deg
param torso = running * (6 deg)
param toe_off = 0 deg
param heel = 0 deg
param arms = (family > 0.5) * (15 deg)   # shoulder pitch swing
param elbow = running * (-60 deg)   # elbow angle (flexion negative)
param shoulder_roll = 0 deg              # arm abduction
param b_roll = (1 - running) * 2.4876 + running * 1.5   # ankle-strategy balance feedback
param b_roll_rate = 0.3 s
param b_pitch = 1.3405
param b_pitch_rate = 0 s
param yaw_k = 0.6                         # heading feedback on the hip yaws
param z_damp = 0.08 s                      # active damping of the vertical bounce
param hip_r = 1                         # hip strategy on the stance leg
param hip_p = 1
param hip_rd = 0 s
param hip_pd = 0 s
param swing_lv = 0                      # swing hips take the base tilt out of the foot path
param stance_only = true                   # ankle strategy on stance legs only
param fp_x = 0.1 s                        # foot placement gains
param fp_y = 0 s
param fp_py = 0
param sway_start = 3 s                  # the lateral sway starts
param step_start = 6 s                  # the stepping (foot lift) starts
param walk_start = 10 s                 # the stride starts
param step_ramp = 3 s
param walk_ramp = 6 s
param t_ss = 30 s                       # metrics over t_ss to the end (the steady walk)
param ic = 0                            # initial condition 0-9: controller phase and sole height at t = 0
param phase0 = ic * 0.6283 rad
param drop = ic * 0.001 m

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}

body user = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop]; ground_contact = user_shoe < 0.5 }

estimator cop = cop_phase { signal = user.cop_heading[1]; omega = omega_h; cutoff = 8 Hz }

controller walker = lipm_walker {
  body = user
  cop_phase = cop.phase;  omega = omega_h;  k_r = k_r;  cop_offset = cop_offset
  initial_phase = phase0
  step_length = step;  step_width = width;  pelvis_height = hip_h;  com_height = com_h
  max_extension = ext;  double_support = ds;  foot_lift = lift;  swing_end = swing_end;  zmp_shift = zmp_shift;  zmp_inset = zmp_inset
  sway_scale = sway;  com_offset = com_off;  pelvis_pitch = pelvis_pitch;  torso_pitch_bias = torso
  toe_off = toe_off;  heel_strike = heel;  arm_swing = arms;  elbow_bias = elbow;  shoulder_roll_bias = shoulder_roll
  base_rpy = user.base.rpy;  base_angvel = user.base.angvel;  base_linvel = user.base.linvel
  left_foot_quat = user.l_foot.quat;  right_foot_quat = user.r_foot.quat;  heading_gain = yaw_k
  balance_roll = b_roll;  balance_roll_rate = b_roll_rate
  balance_pitch = b_pitch;  balance_pitch_rate = b_pitch_rate
  height_damping = z_damp;  hip_roll_gain = hip_r;  hip_pitch_gain = hip_p;  hip_roll_rate = hip_rd;  hip_pitch_rate = hip_pd;  swing_level = swing_lv;  balance_stance_only = stance_only
  placement_x = fp_x;  placement_y = fp_y;  placement_py = fp_py;  base_pos = user.base.pos
  posture_start = 0 s;  posture_ramp = 1 s
  sway_start = sway_start;  sway_ramp = 3 s
  step_start = step_start; step_ramp = step_ramp
  walk_start = walk_start; walk_ramp = walk_ramp
}
controller user_pd = pd { body = user; joints = all; target = walker.y; kp = kp; kd = kd }
controller track = tracking_error { a = user.joints.angle; b = walker.y }

