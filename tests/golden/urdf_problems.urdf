<?xml version="1.0"?>
<!-- Golden: urdf_problems.sps imports this file; each link or joint below has one problem
     (the massless toe on a fixed joint has none: it is merged into the foot). -->
<robot name="bad_leg">
  <link name="hip">
    <inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="hip_pitch" type="continuous">
    <parent link="hip"/><child link="thigh"/><axis xyz="0 1 0"/>
    <dynamics damping="0.1" friction="0.5"/>
  </joint>
  <link name="thigh">
    <inertial><mass value="7"/><inertia ixx="0.1" ixy="0.01" ixz="0" iyy="0.1" iyz="0" izz="0.3"/></inertial>
  </link>
  <joint name="knee" type="planar">
    <origin xyz="0 0 -0.4"/>
    <parent link="thigh"/><child link="shank"/><axis xyz="0 1 0"/>
  </joint>
  <link name="shank">
    <inertial><mass value="3"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="ankle" type="revolute">
    <origin xyz="0 0 -0.4"/>
    <parent link="shank"/><child link="foot"/><axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.4" effort="100" velocity="10"/>
  </joint>
  <link name="foot">
    <visual><geometry><mesh filename="package://bad_leg/meshes/foot.stl"/></geometry></visual>
  </link>
  <joint name="toe_joint" type="fixed">
    <origin xyz="0.15 0 -0.05"/><parent link="foot"/><child link="toe"/>
  </joint>
  <link name="toe"/>
</robot>
