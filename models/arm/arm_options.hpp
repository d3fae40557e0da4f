#pragma once
// Options of the driven arm, as a scenario's `arm:` block maps onto them (engine/run does the
// mapping). SI units unless the name says otherwise.
#include <map>
#include <string>
#include <vector>

#include "models/arm/jaco_j2n6s300.hpp"
#include "models/arm/robot_description.hpp"
#include "models/plant/dc_motor_params.hpp"
#include "models/plant/solver_options.hpp"

namespace bcisim::arm {

// The drive of one joint: its gear and its motor, when they differ from the arm-wide gear_ratio,
// gear_efficiency and motor (the Caremeal's joints have different reductions; the Jaco's share
// one, so it lists none).
struct JointDriveOptions {
  double gear_ratio = 160.0;        // N, motor turns per link turn
  double gear_efficiency = 0.9;     // η in (0, 1]
  plant::DcMotorParams motor;       // eq. (18); Table I by default
};

struct ArmOptions {
  // "jaco_ode":     the motors coupled to the ODE arm of urdf_path (GearedOdeArm).
  // "caremeal_ode": the same coupling on the Caremeal-like meal-assist robot of paper 2
  //                 (caremeal.hpp); start from caremeal::arm_options(), which fills the fields
  //                 below for it. The factory refuses a URDF whose robot is not "caremeal".
  // "bhattacharyya_2dof_ode": the same coupling on paper 3's 2-DOF arm (bhattacharyya_2dof.hpp);
  //                 start from bhattacharyya_2dof::arm_options(). The factory refuses another
  //                 robot and leveled_joints other than the phi joint.
  // "none":         the motors alone, link angle = motor angle / gear_ratio (MotorOnlyArm).
  std::string kind = "jaco_ode";
  // Required for the ODE kinds. For none it is optional and only supplies the driven joints'
  // position and speed limits (so both kinds fail and count alike); "" means no limits.
  std::string urdf_path = jaco::default_urdf_path();
  std::vector<std::string> driven_joints = jaco::driven_joints();
  // Initial angles (rad, URDF convention) by joint name; joints not listed start at 0. The ODE
  // kinds refuse names that are not moving joints of the URDF; none ignores names that are not
  // driven joints (the wrist has nothing to sit on there).
  std::map<std::string, double> initial_joint_angles_rad = jaco::home_pose();
  double gear_ratio = 160.0;        // N (Jaco2 transmission ratio, REFERENCE.md)
  double gear_efficiency = 0.9;     // η, assumed (gear_coupling.hpp explains the choice)
  // ODE kinds only: add the voltage that holds the current pose against gravity to each driven
  // joint's command. The Jaco's low-level drive holds the arm against gravity by itself; the BCI
  // commands motion on top of that (the paper's G2(s) has no gravity term).
  bool gravity_compensation = true;
  double communication_step_s = 1e-3;   // h: the longest internal step (DESIGN.md: 1 ms)
  double gravity_m_s2 = 9.80665;         // ODE kinds only; at most 1e3 m/s^2 (ode_articulated_arm.hpp)
  plant::DcMotorParams motor;            // Table I, the motor of every driven joint by default
  // Per driven joint (by name), a gear and motor of its own instead of gear_ratio,
  // gear_efficiency and motor above; joints not listed use those. Names that are not driven
  // joints are refused.
  std::map<std::string, JointDriveOptions> joint_drives;
  // ODE kinds only: moving joints whose child a massless parallelogram linkage keeps level
  // (ode_articulated_arm.hpp, "Leveled joints"): the joint's axis is its zero-pose axis, fixed in
  // the world. Empty for the Jaco and the Caremeal; paper 3's arm levels its phi joint
  // (bhattacharyya_2dof.hpp). URDF cannot express the closed chain, so the options carry it.
  std::vector<std::string> leveled_joints;
  // ODE kinds only: weld the held and braked joints in the ODE arm and skip the steps of an arm
  // locked at rest (geared_ode_arm.hpp, point 6). The same motion to round-off, several times
  // cheaper; false steps the full articulated arm with every joint a servo at every step (the
  // reference the tests compare it with).
  bool step_only_what_moves = true;
  plant::SolverOptions solver;           // CVODE settings of the motors
  RobotLoadOptions robot_load;           // density for links whose mass comes from geometry
};

// The drive of driven joint `joint`: its joint_drives entry, or the arm-wide gear and motor.
inline JointDriveOptions joint_drive(const ArmOptions& options, const std::string& joint) {
  const auto it = options.joint_drives.find(joint);
  if (it != options.joint_drives.end()) return it->second;
  return JointDriveOptions{options.gear_ratio, options.gear_efficiency, options.motor};
}

}  // namespace bcisim::arm
