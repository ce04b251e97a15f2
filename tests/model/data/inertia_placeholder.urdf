<?xml version="1.0"?>
<!-- A 1e-6 kg placeholder link whose inertia has ixy > ixx (principal moments -1e-06, 1e-06,
     3e-06 kg m^2): physically impossible, far above round-off for a 12.5 kg robot. -->
<robot name="inertia_placeholder">
  <link name="torso">
    <inertial>
      <mass value="12.5"/>
      <inertia ixx="0.31" ixy="0" ixz="0" iyy="0.27" iyz="0" izz="0.12"/>
    </inertial>
  </link>
  <link name="imu_placeholder">
    <inertial>
      <mass value="1e-6"/>
      <inertia ixx="1e-6" ixy="2e-6" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <parent link="torso"/>
    <child link="imu_placeholder"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <joint name="hip" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0.1 -0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="10"/>
  </joint>
</robot>
