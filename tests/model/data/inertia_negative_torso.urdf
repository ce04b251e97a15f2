<?xml version="1.0"?>
<!-- A real robot whose torso inertia has a principal moment of -0.02 kg m^2 (a wrong sign in
     the export): physically impossible. -->
<robot name="inertia_negative_torso">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.05"/>
      <mass value="20"/>
      <inertia ixx="0.4" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="-0.02"/>
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.2"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="hip" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0.1 -0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="50" velocity="10"/>
  </joint>
</robot>
