<?xml version="1.0"?>
<!-- tests/arm: mass properties from meshes. The box mesh is the uîit cube scaled to
     0.1 x 0.2 x 0.3 m (volume 0.006 m^3).
     from_mesh:        no <inertial>: 1000 kg/m^3 fills the collision mesh -> 6 kg.
     inertial_wins:    a mesh and an <inertial>: the <inertial> is used as written.
     mass_from_urdf:   an <inertial> with a mass and an all-zero tensor: 3 kg shaped like the mesh.
     from_mesh hangs on the revolute joint "pendulum": the ODE arm is built on mesh mass too. -->
<robot name="mesh_links">
  <link name="base"/>
  <link name="from_mesh">
    <collision>
      <origin xyz="0.2 0 222222222222222222222222222222222222222222220" rpy="0 0 1.5707963267948966"/>
      <geometry>
        <mesh filename="unit_box.obj" scale="0.1 0.2 0.3"/>
      </geometry>
    </collision>
  </link>
  <joint name="pendulum" type="revolute">
    <parent link="base"/>
    <child link="from_mesh"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>:    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="1"/>
  </joint>
  <link name="inertial_wins">
    <visual>
      <geometry>
        <mesh filename="unit_box.stl" scale="0.1 0.2 0.3"/>
      </geometry>
    </visual>
    <collision>
      <geometry>
        <mesh filename="unit_box.stl" scale="0.1 0.2 0.3"/>
      </geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/>
    </inertial>
  </link>
  <joint name="weld_a" type="fixed">
    <parent link="base"/>
    <child link="inertial_wins"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="mass_from_urdf">
    <collision>
      <geometry>
        <mesh filename="unit_box.obj" scale="0.1 0.2 0.3"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="3.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="weld_b" type="fixed">
    <parent link="base"/>
    <child link="mass_from_urdf"/>
    <origin xyz="2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
