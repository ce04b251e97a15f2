<?xml version="1.0"?>
<!-- A gripper-like model for the mimic-joint tests: a wrist on a (floating) base carries a palm
     with two revolute fingers; the right finger mimics the left one with multiplier -1 and an
     offset of 0.1 rad, so the gripper has one finger coordinate. Fingertip frames are merged
     fixed links. -->
<robot name="mimic_gripper">
  <link name="base">
    <inertial>
      <origin xyz="0.01 -0.02 0.03"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0.002" izz="0.025"/>
    </inertial>
  </link>
  <link name="palm">
    <inertial>
      <origin xyz="0 0.01 0.04" rpy="0.1 0 0.2"/>
      <mass value="0.6"/>
      <inertia ixx="0.002" ixy="0" ixz="0.0002" iyy="0.0015" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="left_finger">
    <inertial>
      <origin xyz="0.005 0.01 0.03"/>
      <mass value="0.1"/>
      <inertia ixx="2e-5" ixy="1e-6" ixz="0" iyy="3e-5" iyz="0" izz="1.5e-5"/>
    </inertial>
  </link>
  <link name="right_finger">
    <inertial>
      <origin xyz="-0.004 -0.012 0.028"/>
      <mass value="0.12"/>
      <inertia ixx="2.5e-5" ixy="0" ixz="2e-6" iyy="3e-5" iyz="0" izz="1.8e-5"/>
    </inertial>
  </link>
  <link name="left_tip"/>
  <link name="right_tip"/>
  <joint name="wrist" type="revolute">
    <parent link="base"/>
    <child link="palm"/>
    <origin xyz="0.1 0.02 0.3" rpy="0.2 -0.1 0.3"/>
    <axis xyz="0.2 0.1 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="3"/>
  </joint>
  <joint name="left_finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0.02 0.03 0.08" rpy="0 0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="5" velocity="2"/>
  </joint>
  <joint name="right_finger_joint" type="revolute">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0.02 -0.03 0.08" rpy="0 -0.1 0.05"/>
    <axis xyz="1 0.1 0"/>
    <limit lower="-0.6" upper="0.6" effort="5" velocity="2"/>
    <mimic joint="left_finger_joint" multiplier="-1" offset="0.1"/>
  </joint>
  <joint name="left_tip_joint" type="fixed">
    <parent link="left_finger"/>
    <child link="left_tip"/>
    <origin xyz="0.01 0.005 0.06"/>
  </joint>
  <joint name="right_tip_joint" type="fixed">
    <parent link="right_finger"/>
    <child link="right_tip"/>
    <origin xyz="-0.01 -0.005 0.06"/>
  </joint>
</robot>
