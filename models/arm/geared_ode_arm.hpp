#pragma once
// `arm: jaco_ode` and `arm: caremeal_ode`: one DC motor (plant::DcMotor, eq. 18, Table I) per
// driven joint, coupled through a gear (gear_coupling.hpp) to the ODE articulated arm of a URDF
// (ode_articulated_arm.hpp). Joints that are not driven are held at their initial angle. Every
// joint has the arm-wide gear and motor (ArmOptions::gear_ratio, gear_efficiency, motor) unless
// ArmOptions::joint_drives gives it its own; N, η and the motor below are then that joint's.
//
// Coupling scheme (explicit co-simulation at the communication step h, default 1 ms):
//  1. Over [t, t+h] each motor integrates (CVODE) with its voltage held and a load torque held:
//     the torque τ_j(t) the arm needed at that joint during the previous step, reflected
//     through the gear, τ_load = τ_j / (N η) when the motor drives the link and τ_j η / N when
//     the link back-drives it, τ_j / N at rest and in between within a small speed band
//     (gear_coupling.hpp; judged from τ_j and the link speed at t).
//  2. The gear is rigid: the ODE joint is servoed onto θ_link(t+h) = θ_motor(t+h) / N (a hinge
//     velocity motor asked for (θ_target - θ(t)) / h with unbounded torque), and the torque it
//     applied, read through dJointFeedback, is τ_j(t+h) for the next step.
//  3. The one-step delay of the load is stable because the motor side dominates: the link
//     inertia seen at the motor, I / (N² η), is a few percent of J_m (the reflected motor
//     inertia J_m N² ≈ 15.9 kg·m² against at most ~0.6 kg·m² of Jaco arm about joint 2), so
//     a load error decays by that ratio per step. create() refuses options where a
//     pose-independent bound on the ratio reaches 0.5 (a small gear ratio, a heavy arm).
//  4. The initial load is the static holding torque of the initial pose and, with gravity
//     compensation, each motor starts with the current that balances it, so an arm that starts
//     at rest under compensation with 0 V commanded stays at rest.
//  5. Hold order: while the caller's voltage is unchanged, the coupling inputs (the reflected
//     load of 1., the gravity-compensation voltage) are held to FIRST order: they ramp over the
//     step from the previous step's values to the new ones (DcMotor::advance_to_ramped), so the
//     inputs are continuous and CVODE keeps its BDF history. With a zero-order hold every 1 ms
//     step was an input jump and a solver restart (about 86 % of the cost); the ramp lags the
//     measured torque by half a step more, well inside the margin of 3. A change of the caller's
//     voltage is a real jump: zero-order, restart. A caller's voltage that is a known function of
//     time (plant::VoltageProfile, eq. (11)'s exponential) goes to the motor as that function,
//     added to the ramped compensation voltage, and is smooth while the profile is unchanged.
//     With VoltageHold::kRamp a caller's constant voltage that changes is ramped too, from the
//     previous step's (a causal first-order hold, for a feedback controller that moves it at every
//     step). (Speed: tests/bench/bench_closed_loop, bench_ha2021_meal.)
//  6. Not stepping what does not move (issue 16). The joints that are not driven are welded in
//     the ODE arm (OdeArticulatedArm::Options::locked_joints), and so are the braked ones once
//     the arm is at rest (every joint's rate below 1e-6 rad/s after a step): a brake engaging
//     or releasing at rest rebuilds the ODE arm, so that dWorldStep solves only for the joints
//     that can move. A brake engaging in motion leaves its joint a servo with a fixed target
//     until the next relock. Once every driven joint is braked and the arm is at rest, neither
//     the motors nor ODE are stepped until a brake is released.
// Measured (tests/arm, geared_ode_arm_test.cpp): halving h changes the link trajectories of
// 2 s moves at 2 V by at most 0.0025 % of the move (DESIGN.md allows 0.1 %), and the energy books
// close to 0.01-0.02 % of the electrical input (allowed: 1 %).
//
// Gravity compensation (ArmOptions::gravity_compensation, default on): each step adds to the
// commanded voltage the holding voltage V_g = R_a τ_g / (N K_T) of the current pose, τ_g being
// gravity_torque_n_m(). The Jaco's low-level drive holds the arm; the BCI commands motion on top.
//
// Observables: link_angle_rad() is the ODE joint angle (what the simulated person sees; it equals
// θ_motor / N to ~1e-11 rad); link_speed_rad_s() is θ'_motor / N at the end of the step (the rigid
// gear's exact link speed; ODE's hinge rate is the step's mean, h/2 older).
//
// Failures (StepResult, latched): a driven joint reaching a position limit of the URDF (stamped
// with the interpolated crossing time), a motor's CVODE failure, a non-finite ODE state, or a
// value past a sanity bound (link speed 50 rad/s, drive torque 1e4 N·m: two orders of magnitude
// beyond the Jaco's limits; only a diverging simulation gets there). Speed and effort limits of
// the URDF are counted in limit_report(), not failures. After a failure the arm is never stepped
// again, and its observables are those at the end of the internal step that failed: a state the
// sanity bounds caught within one step of the last sound one (a failed movement's final angle in
// trials.csv is read there), not rolled back to the last sound one. The ODE arm undoes a step that
// leaves a body beyond its bounds (ode_articulated_arm.cpp), so no observable is NaN.
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/arm/arm_options.hpp"
#include "models/arm/arm_plant.hpp"
#include "models/arm/gear_coupling.hpp"
#include "models/arm/motor_drive.hpp"
#include "models/arm/ode_articulated_arm.hpp"
#include "models/arm/or_error.hpp"

namespace bcisim::arm {

class GearedOdeArm final : public ArmPlant {
 public:
  static OrError<std::unique_ptr<GearedOdeArm>> create(const ArmOptions& options);

  std::size_t driven_joint_count() const override { return driven_.size(); }
  const std::string& driven_joint_name(std::size_t i) const override;
  double gear_ratio() const override { return gear_.ratio; }
  double joint_gear_ratio(std::size_t i) const override { return driven_[i].gear.ratio; }
  using ArmPlant::advance_to;
  StepResult advance_to(double t_end_s, std::span<const VoltageProfile> voltages, VoltageHold hold) override;
  double time_s() const override { return t_s_; }
  double link_angle_rad(std::size_t i) const override;
  double link_speed_rad_s(std::size_t i) const override;
  plant::DcMotorState motor_state(std::size_t i) const override;
  plant::DcMotorSolverStats motor_solver_stats(std::size_t i) const override { return driven_[i].drive.solver_stats(); }
  double gravity_torque_n_m(std::size_t i) const override;
  void set_braked(std::size_t i, bool braked) override;
  bool braked(std::size_t i) const override;
  ArmEnergyAccount energy() const override;
  JointLimitReport limit_report(std::size_t i) const override;
  bool failed() const override { return failed_; }
  const std::string& failure_reason() const override { return failure_reason_; }

  // Beyond the common interface.
  const RobotDescription& robot() const { return ode_->robot(); }
  std::optional<double> joint_angle_rad(std::string_view joint) const;   // any moving joint
  // ODE's joint rate after the last step (the velocity the bodies carry, which their kinetic
  // energy is computed from; link_speed_rad_s() is the motor's, h/2 newer).
  std::optional<double> joint_rate_rad_s(std::string_view joint) const;
  std::optional<Eigen::Isometry3d> link_pose(std::string_view link) const;   // world frame
  // Link side, last step (a braked joint: its last driven step's, until it is released).
  double drive_torque_n_m(std::size_t i) const;
  // Stability ratio bound of point 3 above, per driven joint (dimensionless, < 0.5).
  double coupling_ratio_bound(std::size_t i) const;

 private:
  struct Driven {
    std::string name;
    std::size_t joint = 0;            // robot joint index
    std::size_t moving_index = 0;     // index into moving_joints_
    GearParams gear;                  // this joint's (ArmOptions::joint_drives or the arm-wide one)
    MotorDrive drive;
    double link_torque_n_m = 0.0;     // τ_j from the previous ODE step (link side)
    double lower_rad = 0.0;
    double upper_rad = 0.0;
    double speed_limit_rad_s = 0.0;
    double effort_limit_n_m = 0.0;
    double coupling_ratio_bound = 0.0;
    JointLimitReport report;
    VoltageProfile last_command;      // the caller's voltage of the previous step
    bool ramp_ready = false;          // the motor ran the previous step (not braked or released since)
  };

  GearedOdeArm() = default;
  std::optional<std::string> step(double t_a_s, double t_b_s, std::span<const VoltageProfile> voltages, VoltageHold hold);
  bool all_braked() const;
  bool moving_joints_at_rest() const;
  std::optional<std::string> relock();   // rebuilds ode_ with the held and braked joints welded
  StepResult fail(std::string why);

  GearParams gear_;   // the arm-wide gear (ArmOptions::gear_ratio, gear_efficiency)
  bool gravity_compensation_ = true;
  double h_s_ = 1e-3;
  double t_s_ = 0.0;
  std::unique_ptr<OdeArticulatedArm> ode_;
  std::vector<Driven> driven_;
  static constexpr std::size_t kNotDriven = static_cast<std::size_t>(-1);
  std::vector<std::size_t> moving_joints_;            // robot joint index of every hinge
  std::vector<std::size_t> driven_index_of_moving_;   // index into driven_, or kNotDriven
  // Energy books of the gear and the arm (ArmEnergyAccount).
  double gear_loss_j_ = 0.0;
  double gear_output_work_j_ = 0.0;
  double drive_work_j_ = 0.0;
  double hold_work_j_ = 0.0;
  double arm_kinetic_j_ = 0.0;
  double arm_potential_j_ = 0.0;
  double arm_initial_mechanical_j_ = 0.0;
  // Every joint at rest after the last step (true at the start): brake changes then relock.
  bool at_rest_ = true;
  // Every driven joint braked and every joint at rest after the last step: not stepped (step()).
  bool locked_at_rest_ = false;
  bool step_only_what_moves_ = true;       // ArmOptions::step_only_what_moves (and no leveled joints)
  bool relock_pending_ = false;            // relock() before the next step
  OdeArticulatedArm::Options ode_options_;  // as built by create() (locked_joints: the held ones)
  double potential_offset_j_ = 0.0;        // potential of bodies welded to the base by relock(), J
  std::vector<double> q_before_;           // step(): the joint angles at the step's start
  std::vector<VoltageProfile> ramp_from_;       // advance_to(): each joint's voltage at the interval's start
  std::vector<VoltageProfile> step_voltages_;   // advance_to(): the voltages of one internal step
  bool failed_ = false;
  std::string failure_reason_;
};

}  // namespace bcisim::arm
