<?xml version="1.0"?>
<!-- A chain with mimic joints in the middle, for the mimic-joint tests: j2 (revolute) follows
     j1 (q2 = 0.5 q1 + 0.2), j3 (prismatic) follows the revolute j1 (q3 = 0.1 q1 - 0.05), j4 is
     independent, and j5 follows the mimic j2 (q5 = 2 q2 - 0.1, i.e. q5 = q1 + 0.3). -->
<robot name="mimic_chain">
  <link name="base">
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <link name="l1">
    <inertial>
      <origin xyz="0.02 0 0.1"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.012" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <link name="l2">
    <inertial>
      <origin xyz="0 0.03 0.12" rpy="0.3 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.008" ixy="0" ixz="0.0005" iyy="0.009" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <link name="l3">
    <inertial>
      <origin xyz="0.01 0.01 0.05"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0.0001" izz="0.001"/>
    </inertial>
  </link>
  <link name="l4">
    <inertial>
      <origin xyz="0 0 0.08"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0006"/>
    </inertial>
  </link>
  <link name="l5">
    <inertial>
      <origin xyz="0.02 -0.01 0.04"/>
      <mass value="0.3"/>
      <inertia ixx="0.0008" ixy="0.0001" ixz="0" iyy="0.0009" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <link name="tool"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="3"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.05 0 0.2" rpy="0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
    <mimic joint="j1" multiplier="0.5" offset="0.2"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0 0.02 0.25" rpy="0 0.3 0.1"/>
    <axis xyz="0 0.3 1"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
    <mimic joint="j1" multiplier="0.1" offset="-0.05"/>
  </joint>
  <joint name="j4" type="revolute">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0.03 0 0.1" rpy="0 0 0.5"/>
    <axis xyz="1 0 0.2"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <joint name="j5" type="revolute">
    <parent link="l4"/>
    <child link="l5"/>
    <origin xyz="0 0.04 0.15" rpy="-0.2 0.1 0"/>
    <axis xyz="0 1 0.3"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
    <mimic joint="j2" multiplier="2" offset="-0.1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="l5"/>
    <child link="tool"/>
    <origin xyz="0.02 0.01 0.1" rpy="0.1 0.2 0.3"/>
  </joint>
</robot>
