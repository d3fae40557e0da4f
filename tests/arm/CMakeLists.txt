# arm_tests: URDF parsing, mesh mass properties, the motor-only and the ODE arm (issue 5); the
# Caremeal-like meal-assist robot of paper 2 (its URDF, poses, factory kind, and its feeding
# movement tracked on the ODE arm, with caremeal_motion.* as the test driver); paper 3's 2-DOF
# arm (leveled link 2, eq. 1; driven by engine/run/bhattacharyya/arm_motion, paper 3's own driver).
bcisim_test(arm_tests
  SOURCES
    robot_description_test.cpp
    mesh_mass_properties_test.cpp
    motor_only_arm_test.cpp
    geared_ode_arm_test.cpp
    caremeal_motion.cpp
    caremeal_robot_test.cpp
    caremeal_arm_test.cpp
    bhattacharyya_2dof_arm_test.cpp
  LIBS bcisim_arm bcisim_control bcisim_control_ha2021 bcisim_bhattacharyya)

# allocation_tests: the physics inner loop allocates nothing (a counting C allocator for this
# binary alone: it would count every other test's allocations too). Not under the sanitizers,
# which bring their own allocator (issue 17's sanitizer build is to set BCISIM_SANITIZE).
if(NOT BCISIM_SANITIZE)
  bcisim_test(allocation_tests
    SOURCES allocation_test.cpp
    LIBS bcisim_arm)
endif()
