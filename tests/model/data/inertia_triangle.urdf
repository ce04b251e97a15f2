<?xml version="1.0"?>
<!-- A link whose principal moments 0.01, 0.01, 0.05 kg m^2 violate I1 + I2 >= I3. -->
<robot name="inertia_triangle">
  <link name="torso">
    <inertial>
      <mass value="10"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.2"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="torso"/>
    <child link="forearm"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="20" velocity="5"/>
  </joint>
</robot>
