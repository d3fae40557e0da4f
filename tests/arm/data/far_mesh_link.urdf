<?xml version="1.0"?>
<!-- From a fuzz_urdf_loader finding (issue 17): a link whose mass comes from a collision mesh
     placed 2.2e44 m from its joint. Its moment of inertia about the hinge (~3e89 kg m^2) is
     finite, but the first dWorldStep drove the body's quaternion to NaN, and ODE's internal
     assertion (dNormalize4) called abort(). OdeArticulatedArm::build now refuses it
     (tests/arm/geared_ode_arm_test.cpp). -->
<robot name="far_mesh_link">
  <link name="base"/>
  <link name="far">
    <collision>
      <origin xyz="0.2 0 222222222222222222222222222222222222222222220" rpy="0 0 1.5707963267948966"/>
      <geometry>
        <mesh filename="../../../models/arm/robots/meshes/unit_box.obj" scale="0.1 0.2 0.3"/>
      </geometry>
    </collision>
  </link>
  <joint name="pendulum" type="revolute">
    <parent link="base"/>
    <child link="far"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="1"/>
  </joint>
</robot>
