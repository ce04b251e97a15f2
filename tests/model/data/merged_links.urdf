<?xml version="1.0"?>
<!-- Test fixture: a fixed-joint child merged into its parent (hand-computed inertia in
     test_urdf_loader.cc), a joint hanging from a merged link, continuous and prismatic joints,
     every collision shape. -->
<robot name="merged_links">
  <link name="base">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.3"/>
    </inertial>
    <visual>
      <geometry><box size="1 1 1"/></geometry>
      <material name="undefined_material"/>
    </visual>
    <collision name="base_box">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.4 0.2 0.1"/></geometry>
    </collision>
  </link>
  <joint name="sensor_mount" type="fixed">
    <origin xyz="0 0.2 0" rpy="0 0 1.5707963267948966"/>
    <parent link="base"/>
    <child link="sensor"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <collision>
      <origin xyz="0.1 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <parent link="sensor"/>
    <child link="arm"/>
    <axis xyz="0 0 2"/>
    <limit lower="-1.5" upper="2.5" effort="30" velocity="4"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="arm">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="tool_mount" type="fixed">
    <origin xyz="0 0 0.2"/>
    <parent link="arm"/>
    <child link="tool"/>
  </joint>
  <link name="tool"/>
  <joint name="wrist" type="continuous">
    <origin xyz="0 0 0.2"/>
    <parent link="tool"/>
    <child link="hand"/>
    <axis xyz="1 0 0"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="hand">
    <inertial>
      <mass value="0.25"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
    <collision>
      <geometry><mesh filename="meshes/cube.obj" scale="2 2 2"/></geometry>
    </collision>
  </link>
  <joint name="slider" type="prismatic">
    <origin xyz="-0.2 0 0"/>
    <parent link="base"/>
    <child link="carriage"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.2" effort="10" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial>
      <mass value="0.3"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <collision>
      <geometry><mesh filename="package://wbp_missing_package/meshes/cube.obj"/></geometry>
    </collision>
  </link>
  <transmission name="slider_transmission">
    <type>transmission_interface/SimpleTransmission</type>
  </transmission>
  <gazebo reference="base"><mu1>1.0</mu1></gazebo>
</robot>
