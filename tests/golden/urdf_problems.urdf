<?xml version="1.0"?>
<!-- Golden: urdf_problems.sps imports this file; each link or joint below has one problem. -->
<robot name="bad_leg">
  <link name="hip">
    <inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="hip_pitch" type="continuous">
    <parent link="hip"/><child link="thigh"/><axis xyz="0 1 0"/>
    <dynamics damping="0.1" friction="0.5"/>
  </joint>
  <link name="thigh">
    <inertial><mass value="7"/><inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.1" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="knee" type="planar">
    <origin xyz="0 0 -0.4"/>
    <parent link="thigh"/><child link="shank"/><axis xyz="0 1 0"/>
  </joint>
  <link name="shank"/>
</robot>
