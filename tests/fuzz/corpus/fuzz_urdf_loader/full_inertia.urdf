<?xml version="1.0"?>
<!-- tests/arm: a two-link arm with a full (non-diagonal) inertia tensor whose frame is rotated
     and offset from the link frame, one revolute joint with limits, one continuous joint and a
     fixed joint that welds a tool to link_2. -->
<robot name="full_inertia">
  <link name="base"/>
  <link name="link_1">
    <inertial>
      <origin xyz="0.1 0.02 -0.03" rpy="0.3 -0.2 0.5"/>
      <mass value="2.0"/>
      <inertia ixx="0.05" ixy="0.004" ixz="-0.003" iyy="0.04" iyz="0.002" izz="0.03"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="link_1"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="30" velocity="1.2"/>
  </joint>
  <link name="link_2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 2 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="link_2"/>
    <child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
</robot>
