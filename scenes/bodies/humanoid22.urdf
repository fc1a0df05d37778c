<?xml version="1.0"?>
<!-- Body 'robot' of scenes/walk.sps, written by `stylephase export --urdf` (docs/urdf.md).
     Link frames are parallel to the world's in the zero pose (every rpy is 0). -->
<robot name="robot">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.02449" rpy="0 0 0"/>
      <mass value="8.52"/>
      <inertia ixx="0.0799815355" ixy="0" ixz="0" iyy="0.044584056376" iyz="0" izz="0.09257297767600002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.02449" rpy="0 0 0"/>
      <geometry><box size="0.20066 0.3002 0.1501"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.02449" rpy="0 0 0"/>
      <geometry><box size="0.20066 0.3002 0.1501"/></geometry>
    </collision>
  </link>
  <joint name="waist_yaw" type="continuous">
    <origin xyz="0 0 0.09954" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="waist_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="waist_yaw">
    <inertial>
      <origin xyz="0 0 0.07031" rpy="0 0 0"/>
      <mass value="8.34"/>
      <inertia ixx="0.0680986715" ixy="0" ixz="0" iyy="0.036290953166" iyz="0" izz="0.07690378635"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07031" rpy="0 0 0"/>
      <geometry><box size="0.18012 0.27966 0.14062"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07031" rpy="0 0 0"/>
      <geometry><box size="0.18012 0.27966 0.14062"/></geometry>
    </collision>
  </link>
  <joint name="waist_pitch" type="continuous">
    <origin xyz="0 0 0.14062" rpy="0 0 0"/>
    <parent link="waist_yaw"/>
    <child link="waist_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="waist_pitch">
    <inertial>
      <origin xyz="0 0 0.10744000000000001" rpy="0 0 0"/>
      <mass value="12.959999999999999"/>
      <inertia ixx="0.147196930752" ixy="0" ixz="0" iyy="0.09335287800000001" iyz="0" izz="0.140815233648"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.10744000000000001" rpy="0 0 0"/>
      <geometry><box size="0.20066 0.3002 0.21488000000000002"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.10744000000000001" rpy="0 0 0"/>
      <geometry><box size="0.20066 0.3002 0.21488000000000002"/></geometry>
    </collision>
  </link>
  <joint name="head" type="fixed">
    <origin xyz="0 0 0.21488000000000002" rpy="0 0 0"/>
    <parent link="waist_pitch"/>
    <child link="head"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0 0 0.18802" rpy="0 0 0"/>
      <mass value="4.86"/>
      <inertia ixx="0.019261563350400003" ixy="0" ixz="0" iyy="0.019261563350400003" iyz="0" izz="0.019261563350400003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.18802" rpy="0 0 0"/>
      <geometry><sphere radius="0.09954"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.18802" rpy="0 0 0"/>
      <geometry><sphere radius="0.09954"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="continuous">
    <origin xyz="0 0.0869 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="l_hip_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="l_hip_yaw">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.24"/>
      <inertia ixx="9.586176000000002e-05" ixy="0" ixz="0" iyy="9.586176000000002e-05" iyz="0" izz="9.586176000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_yaw"/>
    <child link="l_hip_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_hip_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.24"/>
      <inertia ixx="9.586176000000002e-05" ixy="0" ixz="0" iyy="9.586176000000002e-05" iyz="0" izz="9.586176000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_roll"/>
    <child link="l_hip_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l_hip_pitch">
    <inertial>
      <origin xyz="0 0 -0.167638" rpy="0 0 0"/>
      <mass value="5.52"/>
      <inertia ixx="0.08629655376000003" ixy="0" ixz="0" iyy="0.08629655376000003" iyz="0" izz="0.009948653280000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06004" length="0.26702000000000004"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.06003999999999998" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.32706" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06004" length="0.26702000000000004"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.06003999999999998" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.32706" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </collision>
  </link>
  <joint name="l_knee" type="continuous">
    <origin xyz="0 0 -0.3871" rpy="0 0 0"/>
    <parent link="l_hip_pitch"/>
    <child link="l_knee"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l_knee">
    <inertial>
      <origin xyz="0 0 -0.16830160000000002" rpy="0 0 0"/>
      <mass value="2.61"/>
      <inertia ixx="0.03596164056" ixy="0" ixz="0" iyy="0.03596164056" iyz="0" izz="0.0025541167680000003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19434" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04424" length="0.3002"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.04424" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.34444" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19434" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04424" length="0.3002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.04424" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.34444" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="continuous">
    <origin xyz="0 0 -0.38868" rpy="0 0 0"/>
    <parent link="l_knee"/>
    <child link="l_ankle_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l_ankle_pitch">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="2.6961119999999996e-05" ixy="0" ixz="0" iyy="2.6961119999999996e-05" iyz="0" izz="2.6961119999999996e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_pitch"/>
    <child link="l_ankle_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_ankle_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.3480559999999998e-05" ixy="0" ixz="0" iyy="1.3480559999999998e-05" iyz="0" izz="1.3480559999999998e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </collision>
  </link>
  <joint name="l_foot" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_roll"/>
    <child link="l_foot"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <mass value="0.87"/>
      <inertia ixx="0.000822775994" ixy="0" ixz="0" iyy="0.0044568541250000005" iyz="0" izz="0.004729061581"/>
    </inertial>
    <visual>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <geometry><box size="0.24016 0.0869 0.06162"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <geometry><box size="0.24016 0.0869 0.06162"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_pitch" type="continuous">
    <origin xyz="0 0.18012 0.20540000000000003" rpy="0 0 0"/>
    <parent link="waist_pitch"/>
    <child link="l_shoulder_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l_shoulder_pitch">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="7.189632000000001e-05" ixy="0" ixz="0" iyy="7.189632000000001e-05" iyz="0" izz="7.189632000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_pitch"/>
    <child link="l_shoulder_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l_shoulder_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="7.189632000000001e-05" ixy="0" ixz="0" iyy="7.189632000000001e-05" iyz="0" izz="7.189632000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_roll"/>
    <child link="l_shoulder_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="l_shoulder_yaw">
    <inertial>
      <origin xyz="0 0 -0.128138" rpy="0 0 0"/>
      <mass value="1.3199999999999998"/>
      <inertia ixx="0.011820354144000001" ixy="0" ixz="0" iyy="0.011820354144000001" iyz="0" izz="0.0010297650000000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14694000000000002" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03950000000000001" length="0.21488000000000002"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.03950000000000001" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.25438000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14694000000000002" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03950000000000001" length="0.21488000000000002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.03950000000000001" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.25438000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="continuous">
    <origin xyz="0 0 -0.29388000000000003" rpy="0 0 0"/>
    <parent link="l_shoulder_yaw"/>
    <child link="l_elbow"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="l_elbow">
    <inertial>
      <origin xyz="0 0 -0.15863200000000002" rpy="0 0 0"/>
      <mass value="1.3199999999999998"/>
      <inertia ixx="0.018038487120000002" ixy="0" ixz="0" iyy="0.018038487120000002" iyz="0" izz="0.0006590496000000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20066" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0316" length="0.33812000000000003"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.03159999999999999" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.36972000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.20066" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0316" length="0.33812000000000003"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.03159999999999999" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.36972000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="continuous">
    <origin xyz="0 -0.0869 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="r_hip_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="r_hip_yaw">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.24"/>
      <inertia ixx="9.586176000000002e-05" ixy="0" ixz="0" iyy="9.586176000000002e-05" iyz="0" izz="9.586176000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_yaw"/>
    <child link="r_hip_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_hip_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.24"/>
      <inertia ixx="9.586176000000002e-05" ixy="0" ixz="0" iyy="9.586176000000002e-05" iyz="0" izz="9.586176000000002e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_roll"/>
    <child link="r_hip_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="r_hip_pitch">
    <inertial>
      <origin xyz="0 0 -0.167638" rpy="0 0 0"/>
      <mass value="5.52"/>
      <inertia ixx="0.08629655376000003" ixy="0" ixz="0" iyy="0.08629655376000003" iyz="0" izz="0.009948653280000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06004" length="0.26702000000000004"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.06003999999999998" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.32706" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19355" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06004" length="0.26702000000000004"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.06003999999999998" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.32706" rpy="0 0 0"/>
      <geometry><sphere radius="0.06004"/></geometry>
    </collision>
  </link>
  <joint name="r_knee" type="continuous">
    <origin xyz="0 0 -0.3871" rpy="0 0 0"/>
    <parent link="r_hip_pitch"/>
    <child link="r_knee"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="r_knee">
    <inertial>
      <origin xyz="0 0 -0.16830160000000002" rpy="0 0 0"/>
      <mass value="2.61"/>
      <inertia ixx="0.03596164056" ixy="0" ixz="0" iyy="0.03596164056" iyz="0" izz="0.0025541167680000003"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.19434" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04424" length="0.3002"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.04424" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.34444" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.19434" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04424" length="0.3002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.04424" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.34444" rpy="0 0 0"/>
      <geometry><sphere radius="0.04424"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="continuous">
    <origin xyz="0 0 -0.38868" rpy="0 0 0"/>
    <parent link="r_knee"/>
    <child link="r_ankle_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="r_ankle_pitch">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="2.6961119999999996e-05" ixy="0" ixz="0" iyy="2.6961119999999996e-05" iyz="0" izz="2.6961119999999996e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_ankle_pitch"/>
    <child link="r_ankle_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_ankle_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.3480559999999998e-05" ixy="0" ixz="0" iyy="1.3480559999999998e-05" iyz="0" izz="1.3480559999999998e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0237"/></geometry>
    </collision>
  </link>
  <joint name="r_foot" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_ankle_roll"/>
    <child link="r_foot"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <mass value="0.87"/>
      <inertia ixx="0.000822775994" ixy="0" ixz="0" iyy="0.0044568541250000005" iyz="0" izz="0.004729061581"/>
    </inertial>
    <visual>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <geometry><box size="0.24016 0.0869 0.06162"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.06952 0 -0.03081" rpy="0 0 0"/>
      <geometry><box size="0.24016 0.0869 0.06162"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pitch" type="continuous">
    <origin xyz="0 -0.18012 0.20540000000000003" rpy="0 0 0"/>
    <parent link="waist_pitch"/>
    <child link="r_shoulder_pitch"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="r_shoulder_pitch">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="7.189632000000001e-05" ixy="0" ixz="0" iyy="7.189632000000001e-05" iyz="0" izz="7.189632000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_roll" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_pitch"/>
    <child link="r_shoulder_roll"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="r_shoulder_roll">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.18"/>
      <inertia ixx="7.189632000000001e-05" ixy="0" ixz="0" iyy="7.189632000000001e-05" iyz="0" izz="7.189632000000001e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_roll"/>
    <child link="r_shoulder_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="r_shoulder_yaw">
    <inertial>
      <origin xyz="0 0 -0.128138" rpy="0 0 0"/>
      <mass value="1.3199999999999998"/>
      <inertia ixx="0.011820354144000001" ixy="0" ixz="0" iyy="0.011820354144000001" iyz="0" izz="0.0010297650000000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.14694000000000002" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03950000000000001" length="0.21488000000000002"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.03950000000000001" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.25438000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.14694000000000002" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03950000000000001" length="0.21488000000000002"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.03950000000000001" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.25438000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.03950000000000001"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="continuous">
    <origin xyz="0 0 -0.29388000000000003" rpy="0 0 0"/>
    <parent link="r_shoulder_yaw"/>
    <child link="r_elbow"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="r_elbow">
    <inertial>
      <origin xyz="0 0 -0.15863200000000002" rpy="0 0 0"/>
      <mass value="1.3199999999999998"/>
      <inertia ixx="0.018038487120000002" ixy="0" ixz="0" iyy="0.018038487120000002" iyz="0" izz="0.0006590496000000002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.20066" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0316" length="0.33812000000000003"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.03159999999999999" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 -0.36972000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.20066" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0316" length="0.33812000000000003"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.03159999999999999" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.36972000000000005" rpy="0 0 0"/>
      <geometry><sphere radius="0.0316"/></geometry>
    </collision>
  </link>
  <!-- The body's points and contact points (URDF has no element for them), as the scene
       block that adds them to the imported body:
  body robot = urdf("...") {
  link pelvis {
    point pelvis_cuff = [0, 0, 0] m
  }
  link l_hip_pitch {
    point l_thigh_cuff = [0, 0, -0.1896] m
  }
  link l_knee {
    point l_shank_cuff = [0, 0, -0.1896] m
  }
  link l_foot {
    contact l_heel_out = [-0.05056, 0.04345, -0.06162] m
    contact l_heel_in = [-0.05056, -0.04345, -0.06162] m
    contact l_toe_out = [0.1896, 0.04345, -0.06162] m
    contact l_toe_in = [0.1896, -0.04345, -0.06162] m
    point l_foot_cuff = [0.06952, 0, 0] m
  }
  link l_shoulder_yaw {
    point l_upper_arm_cuff = [0, 0, -0.1422] m
  }
  link l_elbow {
    point l_forearm_cuff = [0, 0, -0.15800000000000003] m
  }
  link r_hip_pitch {
    point r_thigh_cuff = [0, 0, -0.1896] m
  }
  link r_knee {
    point r_shank_cuff = [0, 0, -0.1896] m
  }
  link r_foot {
    contact r_heel_out = [-0.05056, -0.04345, -0.06162] m
    contact r_heel_in = [-0.05056, 0.04345, -0.06162] m
    contact r_toe_out = [0.1896, -0.04345, -0.06162] m
    contact r_toe_in = [0.1896, 0.04345, -0.06162] m
    point r_foot_cuff = [0.06952, 0, 0] m
  }
  link r_shoulder_yaw {
    point r_upper_arm_cuff = [0, 0, -0.1422] m
  }
  link r_elbow {
    point r_forearm_cuff = [0, 0, -0.15800000000000003] m
  }
  }
  -->
</robot>
