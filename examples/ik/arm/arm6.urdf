<?xml version="1.0"?>
<!-- A 6-dof arm for the fixed-base IK example (examples/ik/arm_reach.yaml), written for wbp.
     Kinematics: yaw-pitch-pitch shoulder/elbow, roll-pitch-roll wrist; about 1.2 m tall when
     stretched up. Inertias are those of the collision primitives (solid cylinders, spheres and
     boxes of the link masses), so they are physically consistent. Collision geometry is kept
     clear of non-adjacent links at the zero configuration. -->
<robot name="arm6">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.00973" ixy="0" ixz="0" iyy="0.00973" iyz="0" izz="0.0128"/>
    </inertial>
    <collision name="base_collision">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="2.0"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0042" ixy="0" ixz="0" iyy="0.0042" iyz="0" izz="0.0036"/>
    </inertial>
    <collision name="shoulder_collision">
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_pitch" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="150" velocity="2.0"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0349" ixy="0" ixz="0" iyy="0.0349" iyz="0" izz="0.003125"/>
    </inertial>
    <collision name="upper_arm_collision">
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="80" velocity="2.5"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0159" ixy="0" ixz="0" iyy="0.0159" iyz="0" izz="0.0012"/>
    </inertial>
    <collision name="forearm_collision">
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.29"/></geometry>
    </collision>
  </link>

  <joint name="wrist_roll" type="revolute">
    <parent link="forearm"/>
    <child link="wrist_link"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="30" velocity="3.0"/>
  </joint>
  <link name="wrist_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000504" ixy="0" ixz="0" iyy="0.000504" iyz="0" izz="0.000368"/>
    </inertial>
    <collision name="wrist_collision">
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.08"/></geometry>
    </collision>
  </link>

  <joint name="wrist_pitch" type="revolute">
    <parent link="wrist_link"/>
    <child link="wrist_pitch_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="3.0"/>
  </joint>
  <link name="wrist_pitch_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00032" iyz="0" izz="0.00032"/>
    </inertial>
    <collision name="wrist_pitch_collision">
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
    </collision>
  </link>

  <joint name="tool_roll" type="revolute">
    <parent link="wrist_pitch_link"/>
    <child link="hand"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="20" velocity="3.0"/>
  </joint>
  <link name="hand">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000547" ixy="0" ixz="0" iyy="0.000547" iyz="0" izz="0.000427"/>
    </inertial>
    <collision name="hand_collision">
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.1"/></geometry>
    </collision>
  </link>

  <!-- Tool point at the tip of the hand, z along the approach direction. -->
  <joint name="tool_joint" type="fixed">
    <parent link="hand"/>
    <child link="tool"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
