#include "models/arm/motor_only_arm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "models/arm/gear_coupling.hpp"
#include "models/arm/joint_limits.hpp"
#include "models/arm/robot_description.hpp"

namespace bcisim::arm {

OrError<std::unique_ptr<MotorOnlyArm>> MotorOnlyArm::create(const ArmOptions& options) {
  using Result = OrError<std::unique_ptr<MotorOnlyArm>>;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const GearParams gear{options.gear_ratio, options.gear_efficiency};
  if (auto why = gear.validate()) return Result::failure("arm: " + *why);
  if (!std::isfinite(options.communication_step_s) || options.communication_step_s <= 0.0)
    return Result::failure("arm: communication_step_s must be finite and > 0");
  if (auto why = options.motor.validate()) return Result::failure("arm: motor: " + *why);
  if (options.driven_joints.empty()) return Result::failure("arm: driven_joints is empty");

  std::optional<RobotDescription> robot;
  if (!options.urdf_path.empty()) {
    auto loaded = load_robot_description(options.urdf_path, options.robot_load);
    if (!loaded) return Result::failure(loaded.error);
    robot = std::move(*loaded.value);
  }

  std::unique_ptr<MotorOnlyArm> arm(new MotorOnlyArm());
  arm->gear_ratio_ = gear.ratio;
  arm->h_s_ = options.communication_step_s;
  for (const auto& [name, drive] : options.joint_drives) {
    if (std::find(options.driven_joints.begin(), options.driven_joints.end(), name) ==
        options.driven_joints.end())
      return Result::failure("arm: joint_drives names " + name + ", which is not a driven joint");
    if (auto why = GearParams{drive.gear_ratio, drive.gear_efficiency}.validate())
      return Result::failure("arm: joint " + name + ": " + *why);
    if (auto why = drive.motor.validate())
      return Result::failure("arm: joint " + name + ": motor: " + *why);
  }
  std::set<std::string> seen;
  for (const std::string& name : options.driven_joints) {
    if (!seen.insert(name).second)
      return Result::failure("arm: driven joint " + name + " is listed twice");
    const JointDriveOptions drive = joint_drive(options, name);
    double lower = -kInf;
    double upper = kInf;
    double speed_limit = kInf;
    if (robot) {
      const auto j = robot->joint_index(name);
      if (!j || !robot->joints[*j].moves())
        return Result::failure(options.urdf_path + ": driven joint " + name +
                               " is not a moving joint");
      lower = robot->joints[*j].lower_rad;
      upper = robot->joints[*j].upper_rad;
      speed_limit = robot->joints[*j].velocity_limit_rad_s;
    }
    const auto it = options.initial_joint_angles_rad.find(name);
    const double q0 = it == options.initial_joint_angles_rad.end() ? 0.0 : it->second;
    if (!std::isfinite(q0) || !(q0 > lower && q0 < upper))
      return Result::failure("arm: initial angle of " + name +
                             " is not finite and strictly inside its limits");
    arm->driven_.push_back(Driven{name, drive.gear_ratio,
                                  MotorDrive(drive.motor, options.solver, drive.gear_ratio * q0, 0.0),
                                  lower, upper, speed_limit, {}, {}, false});
  }
  return Result::success(std::move(arm));
}

StepResult MotorOnlyArm::fail(std::string why) {
  failed_ = true;
  failure_reason_ = std::move(why);
  return StepResult::failure(failure_reason_, t_s_);
}

StepResult MotorOnlyArm::advance_to(double t_end_s, std::span<const VoltageProfile> voltages, VoltageHold hold) {
  if (failed_) return StepResult::failure(failure_reason_, t_s_);
  if (auto why = check_advance_inputs(t_s_, t_end_s, voltages, driven_.size()))
    return fail(*why);
  if (t_end_s == t_s_) return StepResult::success(t_s_);
  const double t0 = t_s_;
  ramp_from_.resize(driven_.size());
  for (std::size_t i = 0; i < driven_.size(); ++i) ramp_from_[i] = driven_[i].last_command;
  auto step = [&](double t_a, double t_b) -> std::optional<std::string> {
    for (std::size_t i = 0; i < driven_.size(); ++i) {
      Driven& d = driven_[i];
      const double q_a = link_angle_rad(i);
      // No arm: nothing loads the motor (τ_load = 0), nothing pulls it down. The motor sees the
      // caller's function of time; the same one as at the previous step is no jump (DcMotor). A
      // constant ramped from the previous step's (VoltageHold::kRamp) keeps the BDF history too.
      const bool ramp = hold == VoltageHold::kRamp && d.ramp_ready && !d.drive.braked();
      const VoltageProfile v = step_voltage(ramp, ramp_from_[i], voltages[i], t0, t_end_s, t_b);
      StepResult r = StepResult::success(t_b);
      if (!v.is_constant()) {
        r = d.drive.advance_to(t_b, 0.0, 0.0, v);
      } else if (ramp && d.last_command.is_constant()) {
        r = d.drive.advance_to_ramped(t_b, v.amplitude_v, 0.0);
      } else {
        r = d.drive.advance_to(t_b, v.amplitude_v, 0.0);
      }
      if (!d.drive.braked()) {
        d.last_command = v;
        d.ramp_ready = true;
      }
      if (!r) return "driven joint " + d.name + ": motor: " + r.reason;
      note_speed(d.report, link_speed_rad_s(i), d.speed_limit_rad_s);
      if (auto why = position_limit_crossing(d.name, d.lower_rad, d.upper_rad, t_a, q_a, t_b, link_angle_rad(i))) return why;
    }
    return std::nullopt;
  };
  if (auto why = for_each_internal_step(t_s_, t_end_s, h_s_, step)) return fail(*why);
  return StepResult::success(t_s_);
}

double MotorOnlyArm::link_angle_rad(std::size_t i) const {
  return driven_[i].drive.state().angle_rad / driven_[i].gear_ratio;
}

double MotorOnlyArm::link_speed_rad_s(std::size_t i) const {
  return driven_[i].drive.state().speed_rad_s / driven_[i].gear_ratio;
}

plant::DcMotorState MotorOnlyArm::motor_state(std::size_t i) const {
  return driven_[i].drive.state();
}

void MotorOnlyArm::set_braked(std::size_t i, bool braked) {
  if (failed_) return;
  if (driven_[i].drive.braked() == braked) return;
  driven_[i].drive.set_braked(braked, t_s_);
  driven_[i].ramp_ready = false;   // a released motor starts from rest with a held step
}

ArmEnergyAccount MotorOnlyArm::energy() const {
  ArmEnergyAccount e;
  for (const Driven& d : driven_) {
    const MotorDriveEnergy m = d.drive.energy();
    e.electrical_input_j += m.electrical_input_j;
    e.motor_resistive_loss_j += m.resistive_loss_j;
    e.motor_viscous_loss_j += m.viscous_loss_j;
    e.motor_stored_change_j += m.stored_change_j;
    e.motor_brake_loss_j += m.brake_loss_j;
    e.motor_load_work_j += m.load_work_j;
  }
  return e;
}

}  // namespace bcisim::arm
