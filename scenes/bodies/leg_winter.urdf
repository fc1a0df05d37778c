<?xml version="1.0"?>
<!--
  A human right leg on a test rig (hip fixed to the world), written by hand from published
  anthropometry, for a 75 kg, 1.75 m subject: D. A. Winter, "Biomechanics and Motor Control
  of Human Movement", 4th ed., Wiley 2009, Table 4.1 (segment masses as fractions of body
  mass; centre of mass from the proximal joint and radius of gyration about it as fractions
  of segment length) and Fig. 4.1 (segment lengths as fractions of height H):
    thigh  0.100 M, length 0.245 H, COM 0.433 L below the hip,  radius of gyration 0.323 L
    shank  0.0465 M, length 0.246 H, COM 0.433 L below the knee, radius of gyration 0.302 L
    foot   0.0145 M, length 0.152 H, width 0.055 H, ankle height 0.039 H (heel 0.032 H
           behind the ankle); inertia of its box
  The transverse moments are m (k L)^2; the long-axis moments those of a cylinder of radius
  0.038 H (thigh) and 0.028 H (shank), the radii scenes/bodies/humanoid22.sps uses.
  Joint ranges: normal adult ranges of motion of the American Academy of Orthopaedic
  Surgeons ("Joint Motion: Method of Measuring and Recording", 1965): hip flexion 120 deg,
  extension 30 deg; knee flexion 135 deg; ankle dorsiflexion 20 deg, plantarflexion 50 deg.
  Frames: z up, x forward; joint angles positive by the right-hand rule about +y, so hip
  flexion and ankle dorsiflexion are negative, knee flexion positive. Total leg mass 12.075 kg.
  Load it with `body leg = urdf("bodies/leg_winter.urdf")` (docs/urdf.md).
-->
<robot name="leg_winter">
  <link name="world"/>
  <joint name="rig" type="fixed">
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="hip_mount"/>
  </joint>
  <link name="hip_mount">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.001667" ixy="0" ixz="0" iyy="0.001667" iyz="0" izz="0.001667"/>
    </inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>

  <joint name="hip" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="hip_mount"/>
    <child link="thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0943951" upper="0.52359878" effort="0" velocity="0"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.18564875" rpy="0 0 0"/>
      <mass value="7.5"/>
      <inertia ixx="0.14383831" ixy="0" ixz="0" iyy="0.14383831" iyz="0" izz="0.016583438"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.214375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0665" length="0.42875"/></geometry>
    </collision>
  </link>

  <joint name="knee" type="revolute">
    <origin xyz="0 0 -0.42875" rpy="0 0 0"/>
    <parent link="thigh"/>
    <child link="shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.3561945" effort="0" velocity="0"/>
  </joint>
  <link name="shank">
    <inertial>
      <origin xyz="0 0 -0.1864065" rpy="0 0 0"/>
      <mass value="3.4875"/>
      <inertia ixx="0.058948725" ixy="0" ixz="0" iyy="0.058948725" iyz="0" izz="0.0041867438"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.21525" rpy="0 0 0"/>
      <geometry><cylinder radius="0.049" length="0.4305"/></geometry>
    </collision>
  </link>

  <joint name="ankle" type="revolute">
    <origin xyz="0 0 -0.4305" rpy="0 0 0"/>
    <parent link="shank"/>
    <child link="foot"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.34906585" upper="0.87266463" effort="0" velocity="0"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0.077 0 -0.034125" rpy="0 0 0"/>
      <mass value="1.0875"/>
      <inertia ixx="0.0012616926" ixy="0" ixz="0" iyy="0.0068343994" iyz="0" izz="0.0072518182"/>
    </inertial>
    <collision>
      <origin xyz="0.077 0 -0.034125" rpy="0 0 0"/>
      <geometry><box size="0.266 0.09625 0.06825"/></geometry>
    </collision>
  </link>
</robot>
