<?xml version="1.0"?>
<!-- Test fixture in Drake's URDF dialect, LittleDog-like (two legs only): a default XML
     namespace, top-level <frame> elements (one on a merged link), <capsule> collisions and
     <limit> elements without effort or velocity. Written for wbp's tests. -->
<robot xmlns="http://drake.mit.edu" xmlns:xacro="http://ros.org/wiki/xacro" name="little_dog_like">
  <link name="body">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0033" ixy="0" ixz="0" iyy="0.0137" iyz="0" izz="0.0158"/>
    </inertial>
    <collision>
      <geometry><box size="0.3 0.15 0.08"/></geometry>
    </collision>
  </link>
  <joint name="imu_mount" type="fixed">
    <origin xyz="0.05 0 0.03"/>
    <parent link="body"/>
    <child link="imu"/>
  </joint>
  <link name="imu"/>
  <joint name="front_left_hip_roll" type="revolute">
    <origin xyz="0.1 0.05 0"/>
    <parent link="body"/>
    <child link="front_left_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="front_left_hip">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/>
    </inertial>
  </link>
  <joint name="front_left_hip_pitch" type="revolute">
    <origin xyz="0 0.02 0"/>
    <parent link="front_left_hip"/>
    <child link="front_left_upper_leg"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="2.4" effort="4"/>
  </joint>
  <link name="front_left_upper_leg">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0.1"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="2e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.05"/>
      <geometry><capsule radius="0.01" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="front_left_knee" type="revolute">
    <origin xyz="0 0 -0.1"/>
    <parent link="front_left_upper_leg"/>
    <child link="front_left_lower_leg"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="1.0"/>
  </joint>
  <link name="front_left_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0.05"/>
      <inertia ixx="5e-5" ixy="0" ixz="0" iyy="5e-5" iyz="0" izz="1e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.05"/>
      <geometry><capsule radius="0.008" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.1"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="back_right_hip_roll" type="revolute">
    <origin xyz="-0.1 -0.05 0"/>
    <parent link="body"/>
    <child link="back_right_hip"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6"/>
  </joint>
  <link name="back_right_hip">
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/>
    </inertial>
  </link>
  <joint name="back_right_hip_pitch" type="revolute">
    <origin xyz="0 -0.02 0"/>
    <parent link="back_right_hip"/>
    <child link="back_right_upper_leg"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.5" upper="2.4" velocity="20"/>
  </joint>
  <link name="back_right_upper_leg">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0.1"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="2e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.05"/>
      <geometry><capsule radius="0.01" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="back_right_knee" type="revolute">
    <origin xyz="0 0 -0.1"/>
    <parent link="back_right_upper_leg"/>
    <child link="back_right_lower_leg"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="3.1"/>
  </joint>
  <link name="back_right_lower_leg">
    <inertial>
      <origin xyz="0 0 -0.05"/>
      <mass value="0.05"/>
      <inertia ixx="5e-5" ixy="0" ixz="0" iyy="5e-5" iyz="0" izz="1e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.05"/>
      <geometry><capsule radius="0.008" length="0.1"/></geometry>
    </collision>
  </link>
  <frame name="front_left_foot_center" link="front_left_lower_leg" xyz="0 0 -0.1" rpy="0 0 0"/>
  <frame name="back_right_foot_center" link="back_right_lower_leg" xyz="0 0 -0.1" rpy="0 0 0"/>
  <frame name="imu_sensor" link="imu" xyz="0.01 0 0" rpy="0 0 3.141592653589793"/>
</robot>
