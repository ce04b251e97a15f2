<?xml version="1.0"?>
<!-- A CAD export whose massless sensor link carries an all-zero inertia with exporter
     round-off (principal moments -2.4e-35, 0, 2.4e-35): round-off, not an invalid inertia. -->
<robot name="inertia_round_off">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="12.5"/>
      <inertia ixx="0.31" ixy="0" ixz="0" iyy="0.27" iyz="0" izz="0.12"/>
    </inertial>
  </link>
  <link name="camera">
    <inertial>
      <mass value="0"/>
      <inertia ixx="1.3e-20" ixy="-2.1e-21" ixz="2.4e-35" iyy="-1.1e-20" iyz="3e-21" izz="4e-21"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="torso"/>
    <child link="camera"/>
    <origin xyz="0.2 0 0.1"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0.1 -0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="10"/>
  </joint>
</robot>
