#pragma once
// The rigid-body part of the arm: an ODE world holding one body per rigid group of the URDF
// (links welded by fixed joints are merged into one body with combined mass properties, which is
// exact and avoids ODE's soft fixed joint), one hinge per moving joint, gravity along -z of the
// root frame. The root group is the world itself: the base is bolted down.
//
// Every hinge is a rigid position servo. Before each step the caller sets a target angle per
// joint; the hinge's velocity motor is then asked for the velocity (target - q) / h with an
// unbounded torque (dParamFMax = dInfinity), so after the step the joint sits on its target (to
// the orientation integrator's O(h² ω²), corrected on the next step, never accumulated) and the
// motor row's torque, read back through dJointFeedback, is the torque the gear had to transmit.
// A held or braked joint is the same servo with a constant target.
//
// Leveled joints (Options::leveled_joints; robot_description.hpp, link_poses): the child of such
// a joint keeps its zero-pose world orientation turned by the joint angle about the joint's
// zero-pose axis, fixed in the world, as a parallelogram leveling linkage keeps a palletizing
// robot's wrist level (paper 3's arm, robots/bhattacharyya_2dof_urdf.py). ODE gets, instead of
// a hinge, a ball joint at the anchor (child to parent: the three position rows of the hinge)
// and an angular motor from the child to the world (dAMotorUser, three world-fixed axes): two
// rows perpendicular to the axis hold the child's tilt (the linkage's constraint; its ground
// link is the base, so the world takes the torque), the third is the joint's drive, the same
// rigid servo as a hinge's, its torque read from the motor's feedback. The tilt rows are servoed
// onto zero tilt ((rotation vector of the tilt error) / h, so round-off never accumulates). The
// drive's reaction also goes to the world rather than to the parent; for an axis perpendicular
// to every joint axis above it (paper 3: vertical phi below a horizontal theta axis) that
// changes nothing, since the parent cannot turn about the leveled axis. The leveled joint's
// angle and rate are the child's rotation about the world axis, relative to its zero pose. The
// linkage is massless: bodies beyond a leveled joint load the joints above it with their weight
// at the leveled anchor only (holding_torque_n_m), their moment going to the linkage. At most
// one leveled joint on any path from the root.
//
// Locked joints (Options::locked_joints): a moving joint that a brake or a hold keeps at its
// initial angle is, for the dynamics, a fixed joint at that angle; it is welded (its child joins
// its parent's rigid group, exactly as a fixed joint's does) and ODE gets no hinge for it, so a
// dWorldStep solves only for the joints that can move (issue 16: the Jaco with one of its six
// joints free is one body and one hinge instead of six and six). A locked joint reports its lock
// angle, rate 0, no work, and as its drive torque the static holding torque of the pose, which
// is what a brake at rest carries. An arm with leveled joints locks nothing (the holding torques
// through a linkage assume a body per joint). GearedOdeArm rebuilds its ODE arm with another set
// of locked joints when a brake engages or releases while the arm is at rest.
//
// Stepping is dWorldStep only (DESIGN.md: deterministic; dWorldQuickStep shuffles its rows with
// ODE's global random generator). ERP 0.2 and CFM 1e-10 are set explicitly (ODE's double-precision
// defaults), before any joint exists, since a joint copies the world's CFM when it is created.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "models/arm/ode_handles.hpp"
#include "models/arm/ode_library.hpp"
#include "models/arm/or_error.hpp"
#include "models/arm/robot_description.hpp"

struct dJointFeedback;

namespace bcisim::arm {

class OdeArticulatedArm {
 public:
  struct Options {
    double gravity_m_s2 = 9.80665;   // standard gravity, along -z of the root frame
    double erp = 0.2;                // ODE error reduction parameter of the hinge constraints
    double cfm = 1e-10;              // ODE constraint force mixing (near-rigid)
    // Moving joints kept level by a linkage (see above), by name; build() refuses unknown or
    // fixed joints and a leveled joint below another.
    std::vector<std::string> leveled_joints;
    // Moving joints welded at their initial angle (see above), by name; build() refuses unknown
    // or fixed joints, and any lock in an arm with leveled joints.
    std::vector<std::string> locked_joints;
  };

  // initial_positions_rad: one per robot joint (fixed joints' values ignored). Errors name the
  // link or joint at fault (a moving link without mass, unphysical mass properties); a gravity
  // beyond 1e3 m/s^2 (about 100 g), whose constraint forces could overflow inside ODE, is refused.
  static OrError<std::unique_ptr<OdeArticulatedArm>> build(
      const RobotDescription& robot, std::span<const double> initial_positions_rad,
      const Options& options);

  ~OdeArticulatedArm();
  OdeArticulatedArm(const OdeArticulatedArm&) = delete;
  OdeArticulatedArm& operator=(const OdeArticulatedArm&) = delete;

  const RobotDescription& robot() const { return robot_; }

  // `joint` indexes RobotDescription::joints and must be a moving joint.
  double position_rad(std::size_t joint) const;   // unwrapped (continuous joints keep counting)
  // ODE's hinge rate after the last step: the velocity the positions were advanced with, so the
  // step's change of angle is about h times it.
  double rate_rad_s(std::size_t joint) const;
  double drive_torque_n_m(std::size_t joint) const;   // servo torque on the child, along the axis
  // Work of that torque over the last step, τ h (q'_before + q'_after) / 2. The trapezoid is the
  // work that matches the kinetic energy change of ODE's semi-implicit Euler step exactly (for
  // one body, ½ I (ω'² - ω²) = I (ω' - ω) (ω' + ω) / 2), including the impulsive stop of a
  // brake, where τ Δq would book nothing because the joint does not move during the step.
  double last_step_work_j(std::size_t joint) const;
  void set_target_rad(std::size_t joint, double target_rad);

  // One dWorldStep of h_s seconds. ODE aborts the process on a NaN orientation rather than
  // returning one, so what would overflow is kept from it: a servo asked for more than 1e4 rad/s
  // (an absurd or NaN target) is refused before the step; a step whose result is not finite or
  // leaves a body faster than 1e4 rad/s or 1e4 m/s is undone (the bodies restored to their state
  // before it). Either way the reason is returned and the arm stays at its last good state.
  // An error ODE raises inside the step (ode_library.hpp, OdeError) is returned too, as
  // "ODE step failed: ..."; the world is then left mid-step, and every later step returns the
  // same reason.
  std::optional<std::string> step(double h_s);

  // Torque (N·m) the joint must supply to hold the current pose against gravity: minus the
  // moment of the weights of everything distal to the joint about its axis.
  double holding_torque_n_m(std::size_t joint) const;
  // A bound, valid in every pose, on the moment of inertia about the joint's axis of everything
  // distal to it: Σ m r_max² + λ_max(I_c), r_max the length of the kinematic path to the COM.
  // Not for a locked joint (std::logic_error).
  double inertia_bound_kg_m2(std::size_t joint) const;
  bool locked(std::size_t joint) const { return locked_[joint]; }

  // The state dWorldStep changes, kept to undo a step that diverged (step()).
  struct BodySnapshot {
    std::array<double, 3> position{};
    std::array<double, 4> quaternion{};
    std::array<double, 3> linear_velocity{};
    std::array<double, 3> angular_velocity{};
  };

  double kinetic_energy_j() const;
  double potential_energy_j() const;   // Σ m g z_com
  Eigen::Isometry3d link_pose(std::size_t link) const;   // in the root (world) frame

 private:
  // build()'s parts; each returns the reason when it fails.
  std::optional<std::string> create_world(const Options& options);
  std::optional<std::string> create_bodies(std::span<const double> initial_positions_rad);
  std::optional<std::string> create_hinges(std::span<const double> initial_positions_rad);
  struct Hinge;
  std::optional<std::string> create_leveled(Hinge& h, const JointDescription& jd,
                                            std::size_t parent_body);
  void add_distal_bodies(Hinge& h, const JointDescription& jd);

  struct Body {
    OdeBodyHandle handle;
    double mass_kg = 0.0;
    Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();   // about the COM, body axes
    Eigen::Vector3d com_in_root_m = Eigen::Vector3d::Zero();   // COM in the group root's frame
  };
  struct Hinge {
    std::size_t joint = 0;                         // robot joint index
    std::size_t child_body = 0;                    // index into bodies_
    std::vector<std::size_t> distal_bodies;        // bodies moved by this joint
    double position_rad = 0.0;                     // unwrapped
    double rate_rad_s = 0.0;                       // dJointGetHingeAngleRate after the last step
    double work_j = 0.0;                           // of the servo torque over the last step
    double ode_angle_rad = 0.0;                    // dJointGetHingeAngle after the last step
    double target_rad = 0.0;
    double torque_n_m = 0.0;
    double inertia_bound_kg_m2 = 0.0;
    OdeJointHandle handle;                         // a hinge, or the ball joint if leveled
    std::unique_ptr<dJointFeedback> feedback;      // heap: ODE writes to it during dWorldStep
    // Leveled joints only: the angular motor to the world (feedback attached to it), the world
    // axis, two unit axes perpendicular to it (the tilt rows) and the child body's zero-pose
    // rotation; the anchor is the ball joint's.
    bool leveled = false;
    OdeJointHandle level_motor;
    Eigen::Vector3d world_axis = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d tilt_axis_1 = Eigen::Vector3d::UnitX();
    Eigen::Vector3d tilt_axis_2 = Eigen::Vector3d::UnitY();
    Eigen::Matrix3d zero_rotation = Eigen::Matrix3d::Identity();
  };

  std::string broken_;  // why ODE failed inside a step (this arm steps no more), or empty

  OdeArticulatedArm(RobotDescription robot, const Options& options);
  // A leveled hinge's angle in (-pi, pi] (its child's turn about the world axis) and rate.
  static double leveled_angle_rad(const Hinge& h, dxBody* child);
  static double leveled_rate_rad_s(const Hinge& h, dxBody* child);
  Eigen::Vector3d anchor_m(const Hinge& h) const;
  Eigen::Vector3d axis_world(const Hinge& h) const;
  const Hinge& hinge(std::size_t joint) const;
  Hinge& hinge(std::size_t joint);

  // The static holding torque of a locked joint, from the links beyond it (holding_torque_n_m).
  double locked_holding_torque_n_m(std::size_t joint) const;

  RobotDescription robot_;     // as given (locked joints still moving ones)
  RobotDescription welded_;    // what ODE is built from: locked joints made fixed at their angle
  std::vector<bool> locked_;          // per robot joint
  std::vector<double> locked_rad_;    // per robot joint: the lock angle (unwrapped), if locked
  Options options_;
  std::vector<std::size_t> body_of_link_;          // kNoBody for the world group
  std::vector<Eigen::Isometry3d> link_in_group_root_;
  std::vector<std::size_t> group_root_of_link_;
  std::vector<Eigen::Isometry3d> initial_link_poses_;
  std::vector<std::size_t> hinge_of_joint_;        // kNoHinge for fixed joints
  std::vector<std::size_t> leveled_joint_indices_;  // Options::leveled_joints as joint indices
  // Per body: the leveled hinge (index into hinges_) it is beyond, or none.
  std::vector<std::size_t> leveling_hinge_of_body_;
  // Declaration order = reverse destruction order (ode_handles.hpp): library, the world's
  // threading implementation, world, bodies, hinges.
  OdeLibrary library_;
  OdeThreadingHandle threading_;
  OdeWorldHandle world_;
  std::vector<Body> bodies_;
  std::vector<Hinge> hinges_;
  // step()'s working space, kept so that a step allocates nothing (tests/arm/allocation_test.cpp).
  struct Reading {
    double ode_angle_rad;
    double position_rad;
    double rate_rad_s;
    double torque_n_m;
  };
  std::vector<BodySnapshot> step_snapshots_;
  std::vector<Reading> step_readings_;
};

}  // namespace bcisim::arm
