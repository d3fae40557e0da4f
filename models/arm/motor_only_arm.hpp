#pragma once
// `arm: none`: the DC motors alone (plant::DcMotor, eq. 18, Table I), no arm, no gravity, no
// load. The link side is pure kinematics of the gear: link angle = motor angle / N and link
// speed = motor speed / N, exactly (N and the motor per joint as ArmOptions::joint_drives says), so the response is the plant's G2(s) scaled by 1/N (the
// steady-state speed is K_T / (K_T K_E + R_a B_m) / N = 16.13 / 160 rad/s per volt).
//
// With a urdf_path the driven joints' position limits (a failure, as with jaco_ode) and speed
// limits (counted) come from it, so a scenario can switch between `none` and `jaco_ode` and
// keep its failure semantics; without one there are no limits.
#include <memory>
#include <string>
#include <vector>

#include "models/arm/arm_options.hpp"
#include "models/arm/arm_plant.hpp"
#include "models/arm/motor_drive.hpp"
#include "models/arm/or_error.hpp"

namespace bcisim::arm {

class MotorOnlyArm final : public ArmPlant {
 public:
  static OrError<std::unique_ptr<MotorOnlyArm>> create(const ArmOptions& options);

  std::size_t driven_joint_count() const override { return driven_.size(); }
  const std::string& driven_joint_name(std::size_t i) const override { return driven_[i].name; }
  double gear_ratio() const override { return gear_ratio_; }
  double joint_gear_ratio(std::size_t i) const override { return driven_[i].gear_ratio; }
  using ArmPlant::advance_to;
  StepResult advance_to(double t_end_s, std::span<const VoltageProfile> voltages, VoltageHold hold) override;
  double time_s() const override { return t_s_; }
  double link_angle_rad(std::size_t i) const override;
  double link_speed_rad_s(std::size_t i) const override;
  plant::DcMotorState motor_state(std::size_t i) const override;
  plant::DcMotorSolverStats motor_solver_stats(std::size_t i) const override { return driven_[i].drive.solver_stats(); }
  double gravity_torque_n_m(std::size_t) const override { return 0.0; }
  void set_braked(std::size_t i, bool braked) override;
  bool braked(std::size_t i) const override { return driven_[i].drive.braked(); }
  ArmEnergyAccount energy() const override;
  JointLimitReport limit_report(std::size_t i) const override { return driven_[i].report; }
  bool failed() const override { return failed_; }
  const std::string& failure_reason() const override { return failure_reason_; }

 private:
  struct Driven {
    std::string name;
    double gear_ratio;   // this joint's (ArmOptions::joint_drives or the arm-wide one)
    MotorDrive drive;
    double lower_rad;
    double upper_rad;
    double speed_limit_rad_s;
    JointLimitReport report;
    VoltageProfile last_command;   // the caller's voltage of the previous step
    bool ramp_ready = false;       // the motor ran the previous step (not braked or released since)
  };

  MotorOnlyArm() = default;
  StepResult fail(std::string why);

  double gear_ratio_ = 160.0;
  double h_s_ = 1e-3;
  double t_s_ = 0.0;
  std::vector<Driven> driven_;
  std::vector<VoltageProfile> ramp_from_;   // advance_to(): each joint's voltage at the interval's start
  bool failed_ = false;
  std::string failure_reason_;
};

}  // namespace bcisim::arm
