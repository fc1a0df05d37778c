# A 22-DOF floating-base humanoid (paper Sec. 4.1): per leg hip yaw/roll/pitch, knee, ankle
# pitch/roll; a 2-joint torso (waist yaw, waist pitch); per arm shoulder pitch/roll/yaw and
# elbow. Default 1.58 m tall (sole to the top of the head) and 60 kg.
#
# Segment masses, lengths, centre-of-mass positions and radii of gyration are fractions of
# body mass and height from D. A. Winter, "Biomechanics and Motor Control of Human Movement",
# 4th ed., Wiley 2009, Table 4.1 (masses, COM from the proximal end, radii of gyration about
# the COM) and Fig. 4.1 (segment lengths as fractions of height). Limb inertias (thigh,
# shank, upper arm, forearm with hand) use Winter's radii of gyration for the transverse
# axes and a cylinder of the segment's radius for the long axis; trunk, head, feet and the
# small joint links take the inertia of their shapes. The small links that separate
# intersecting joint axes (hip yaw/roll, ankle pitch/roll, shoulder pitch/roll) take their
# mass from the neighbouring segment so that every Winter segment keeps its mass.
#
# Each moving link carries the name of its joint (the link `r_knee` is the right shank) so
# that joint signals read robot.r_knee.angle; feet and head are fixed links. Every foot is a
# box with a contact point at each of its four sole corners (8 for the two feet).
# Frames: z up, x forward, y to the left; joint angles positive by the right-hand rule about
# the axis (docs/notation.md).

template humanoid22(mass = 60 kg, height = 1.58 m) {
  # Trunk: pelvis (base, frame at hip-joint height), abdomen, thorax, head.
  link pelvis {
    shape = box(0.127 * height, 0.19 * height, 0.095 * height)
    shape_offset = [0, 0, 0.0155 * height]
    mass = 0.142 * mass
    point pelvis_cuff = [0, 0, 0]
  }
  link waist_yaw {
    parent = pelvis; origin = [0, 0, 0.063 * height]
    joint = revolute { axis = [0, 0, 1] }
    shape = box(0.114 * height, 0.177 * height, 0.089 * height)
    shape_offset = [0, 0, 0.0445 * height]
    mass = 0.139 * mass
  }
  link waist_pitch {
    parent = waist_yaw; origin = [0, 0, 0.089 * height]
    joint = revolute { axis = [0, 1, 0] }
    shape = box(0.127 * height, 0.19 * height, 0.136 * height)
    shape_offset = [0, 0, 0.068 * height]
    mass = 0.216 * mass
  }
  link head {
    parent = waist_pitch; origin = [0, 0, 0.136 * height]
    joint = fixed
    shape = sphere(radius = 0.063 * height)
    shape_offset = [0, 0, 0.119 * height]
    mass = 0.081 * mass
  }

  for (side, s) in [(l, 1), (r, -1)] {
    # Leg: thigh 0.245 H, shank 0.246 H, ankle height 0.039 H (hip joint at 0.530 H).
    link {side}_hip_yaw {
      parent = pelvis; origin = [0, s * 0.055 * height, 0]
      joint = revolute { axis = [0, 0, 1] }
      shape = sphere(radius = 0.02 * height); mass = 0.004 * mass
    }
    link {side}_hip_roll {
      parent = {side}_hip_yaw; origin = [0, 0, 0]
      joint = revolute { axis = [1, 0, 0] }
      shape = sphere(radius = 0.02 * height); mass = 0.004 * mass
    }
    link {side}_hip_pitch {
      parent = {side}_hip_roll; origin = [0, 0, 0]
      joint = revolute { axis = [0, 1, 0] }
      shape = capsule(radius = 0.038 * height, length = 0.169 * height)
      shape_offset = [0, 0, -0.1225 * height]
      com = [0, 0, -0.1061 * height]
      mass = 0.092 * mass
      inertia = diag(5.7614e-4 * mass * height^2, 5.7614e-4 * mass * height^2, 6.642e-5 * mass * height^2)
      point {side}_thigh_cuff = [0, 0, -0.12 * height]
    }
    link {side}_knee {
      parent = {side}_hip_pitch; origin = [0, 0, -0.245 * height]
      joint = revolute { axis = [0, 1, 0] }
      shape = capsule(radius = 0.028 * height, length = 0.19 * height)
      shape_offset = [0, 0, -0.123 * height]
      com = [0, 0, -0.10652 * height]
      mass = 0.0435 * mass
      inertia = diag(2.4009e-4 * mass * height^2, 2.4009e-4 * mass * height^2, 1.7052e-5 * mass * height^2)
      point {side}_shank_cuff = [0, 0, -0.12 * height]
    }
    link {side}_ankle_pitch {
      parent = {side}_knee; origin = [0, 0, -0.246 * height]
      joint = revolute { axis = [0, 1, 0] }
      shape = sphere(radius = 0.015 * height); mass = 0.002 * mass
    }
    link {side}_ankle_roll {
      parent = {side}_ankle_pitch; origin = [0, 0, 0]
      joint = revolute { axis = [1, 0, 0] }
      shape = sphere(radius = 0.015 * height); mass = 0.001 * mass
    }
    # Foot: length 0.152 H (heel 0.032 H behind the ankle), width 0.055 H.
    link {side}_foot {
      parent = {side}_ankle_roll; origin = [0, 0, 0]
      joint = fixed
      shape = box(0.152 * height, 0.055 * height, 0.039 * height)
      shape_offset = [0.044 * height, 0, -0.0195 * height]
      mass = 0.0145 * mass
      contact {side}_heel_out = [-0.032 * height, s * 0.0275 * height, -0.039 * height]
      contact {side}_heel_in = [-0.032 * height, -s * 0.0275 * height, -0.039 * height]
      contact {side}_toe_out = [0.12 * height, s * 0.0275 * height, -0.039 * height]
      contact {side}_toe_in = [0.12 * height, -s * 0.0275 * height, -0.039 * height]
      point {side}_foot_cuff = [0.044 * height, 0, 0]
    }

    # Arm: upper arm 0.186 H, forearm 0.146 H plus hand 0.108 H as one link.
    link {side}_shoulder_pitch {
      parent = waist_pitch; origin = [0, s * 0.114 * height, 0.13 * height]
      joint = revolute { axis = [0, 1, 0] }
      shape = sphere(radius = 0.02 * height); mass = 0.003 * mass
    }
    link {side}_shoulder_roll {
      parent = {side}_shoulder_pitch; origin = [0, 0, 0]
      joint = revolute { axis = [1, 0, 0] }
      shape = sphere(radius = 0.02 * height); mass = 0.003 * mass
    }
    link {side}_shoulder_yaw {
      parent = {side}_shoulder_roll; origin = [0, 0, 0]
      joint = revolute { axis = [0, 0, 1] }
      shape = capsule(radius = 0.025 * height, length = 0.136 * height)
      shape_offset = [0, 0, -0.093 * height]
      com = [0, 0, -0.0811 * height]
      mass = 0.022 * mass
      inertia = diag(7.8916e-5 * mass * height^2, 7.8916e-5 * mass * height^2, 6.875e-6 * mass * height^2)
      point {side}_upper_arm_cuff = [0, 0, -0.09 * height]
    }
    link {side}_elbow {
      parent = {side}_shoulder_yaw; origin = [0, 0, -0.186 * height]
      joint = revolute { axis = [0, 1, 0] }
      shape = capsule(radius = 0.02 * height, length = 0.214 * height)
      shape_offset = [0, 0, -0.127 * height]
      com = [0, 0, -0.1004 * height]
      mass = 0.022 * mass
      inertia = diag(1.2043e-4 * mass * height^2, 1.2043e-4 * mass * height^2, 4.4e-6 * mass * height^2)
      point {side}_forearm_cuff = [0, 0, -0.1 * height]
    }
  }
}
