#include "models/arm/geared_ode_arm.hpp"

#include "engine/kernel/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "models/arm/joint_limits.hpp"

namespace bcisim::arm {

namespace {

// Sanity bounds (geared_ode_arm.hpp): far beyond anything the Jaco can do (0.63 rad/s, 80 N·m),
// so only a diverging simulation reaches them.
constexpr double kMaxLinkSpeedRadS = 50.0;
constexpr double kMaxDriveTorqueNm = 1e4;
// Largest admitted bound on I / (N² η J_m): the load error of the explicit coupling is
// multiplied by about this ratio each step (geared_ode_arm.hpp, point 3).
constexpr double kMaxCouplingRatio = 0.5;
// Joint rate below which a locked arm (every driven joint braked, the others held) counts as at
// rest and is no longer stepped, rad/s. The servos put a locked joint back on its target within
// a step or two (ode_articulated_arm.hpp); a residual rate of 1e-6 rad/s would move a joint by
// 1e-9 rad per 1 ms step, which the servo corrects on the next step anyway.
constexpr double kRestRateRadS = 1e-6;

std::string number(double v) { return kernel::format_double("%.9g", v); }

}  // namespace

OrError<std::unique_ptr<GearedOdeArm>> GearedOdeArm::create(const ArmOptions& options) {
  using Result = OrError<std::unique_ptr<GearedOdeArm>>;
  const GearParams gear{options.gear_ratio, options.gear_efficiency};
  if (auto why = gear.validate()) return Result::failure("arm: " + *why);
  if (!std::isfinite(options.communication_step_s) || options.communication_step_s <= 0.0)
    return Result::failure("arm: communication_step_s must be finite and > 0");
  if (auto why = options.motor.validate()) return Result::failure("arm: motor: " + *why);
  if (options.driven_joints.empty()) return Result::failure("arm: driven_joints is empty");
  if (options.urdf_path.empty()) return Result::failure("arm: the ODE arm needs a urdf_path");
  for (const auto& [name, drive] : options.joint_drives) {
    if (std::find(options.driven_joints.begin(), options.driven_joints.end(), name) ==
        options.driven_joints.end())
      return Result::failure("arm: joint_drives names " + name + ", which is not a driven joint");
    const GearParams joint_gear{drive.gear_ratio, drive.gear_efficiency};
    if (auto why = joint_gear.validate()) return Result::failure("arm: joint " + name + ": " + *why);
    if (auto why = drive.motor.validate())
      return Result::failure("arm: joint " + name + ": motor: " + *why);
  }

  auto robot = load_robot_description(options.urdf_path, options.robot_load);
  if (!robot) return Result::failure(robot.error);
  const RobotDescription& r = *robot.value;
  const std::string where = options.urdf_path + ": ";

  // Initial angles: listed ones must be moving joints of this URDF, inside their limits.
  std::vector<double> q0(r.joints.size(), 0.0);
  for (const auto& [name, angle] : options.initial_joint_angles_rad) {
    const auto j = r.joint_index(name);
    if (!j || !r.joints[*j].moves())
      return Result::failure(where + "initial_joint_angles_rad names " + name +
                             ", which is not a moving joint of this robot");
    q0[*j] = angle;
  }
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const JointDescription& jd = r.joints[j];
    if (!jd.moves()) continue;
    if (!std::isfinite(q0[j]) || !(q0[j] > jd.lower_rad && q0[j] < jd.upper_rad))
      return Result::failure(where + "initial angle " + number(q0[j]) + " rad of joint " +
                             jd.name + " is not strictly inside its limits [" +
                             number(jd.lower_rad) + ", " + number(jd.upper_rad) + "] rad");
  }

  OdeArticulatedArm::Options ode_options;
  ode_options.gravity_m_s2 = options.gravity_m_s2;
  ode_options.leveled_joints = options.leveled_joints;
  // The joints that are not driven are held at their initial angles: welded from the start
  // (point 6), unless leveled joints forbid locks.
  if (options.leveled_joints.empty() && options.step_only_what_moves) {
    for (const JointDescription& jd : r.joints)
      if (jd.moves() && std::find(options.driven_joints.begin(), options.driven_joints.end(), jd.name) == options.driven_joints.end())
        ode_options.locked_joints.push_back(jd.name);
  }
  auto ode = OdeArticulatedArm::build(r, q0, ode_options);
  if (!ode) return Result::failure(ode.error);

  std::unique_ptr<GearedOdeArm> arm(new GearedOdeArm());
  GearedOdeArm& a = *arm;
  a.ode_options_ = ode_options;
  a.step_only_what_moves_ = options.step_only_what_moves && options.leveled_joints.empty();
  a.gear_ = gear;
  a.gravity_compensation_ = options.gravity_compensation;
  a.h_s_ = options.communication_step_s;
  a.ode_ = std::move(*ode.value);
  for (std::size_t j = 0; j < r.joints.size(); ++j)
    if (r.joints[j].moves()) a.moving_joints_.push_back(j);
  a.driven_index_of_moving_.assign(a.moving_joints_.size(), kNotDriven);
  std::set<std::string> seen;
  for (const std::string& name : options.driven_joints) {
    const auto j = r.joint_index(name);
    if (!j || !r.joints[*j].moves())
      return Result::failure(where + "driven joint " + name + " is not a moving joint");
    if (!seen.insert(name).second)
      return Result::failure(where + "driven joint " + name + " is listed twice");
    const JointDescription& jd = r.joints[*j];
    const JointDriveOptions drive = joint_drive(options, name);
    const GearParams joint_gear{drive.gear_ratio, drive.gear_efficiency};
    const double motor_side_inertia = joint_gear.ratio * joint_gear.ratio *
                                      joint_gear.efficiency * drive.motor.rotor_inertia;
    const double ratio = a.ode_->inertia_bound_kg_m2(*j) / motor_side_inertia;
    if (ratio >= kMaxCouplingRatio)
      return Result::failure(
          where + "joint " + name + ": the arm beyond it (inertia up to " +
          number(a.ode_->inertia_bound_kg_m2(*j)) + " kg m^2) is too heavy for the explicit "
          "motor-arm coupling with gear_ratio " + number(joint_gear.ratio) +
          " (needs I / (N^2 eta J_m) < " + number(kMaxCouplingRatio) + ", here " +
          number(ratio) + ")");
    std::size_t moving_index = 0;
    while (a.moving_joints_[moving_index] != *j) ++moving_index;
    a.driven_index_of_moving_[moving_index] = a.driven_.size();
    // With gravity compensation the drive is already holding the arm when the run starts: the
    // winding carries the holding current V_g / R_a (else the arm would sag while the current
    // builds up with L_a / R_a = 17 ms). Without it the motor starts unpowered and the arm sags.
    const double holding_torque = a.ode_->holding_torque_n_m(*j);
    const double i0 = options.gravity_compensation
                          ? holding_voltage_v(drive.motor, joint_gear, holding_torque) /
                                drive.motor.armature_resistance
                          : 0.0;
    a.driven_.push_back(Driven{name,
                               *j,
                               moving_index,
                               joint_gear,
                               MotorDrive(drive.motor, options.solver, joint_gear.ratio * q0[*j],
                                          0.0, i0),
                               holding_torque,
                               jd.lower_rad,
                               jd.upper_rad,
                               jd.velocity_limit_rad_s,
                               jd.effort_limit_n_m,
                               ratio,
                               {},
                               {}});
    if (a.driven_.back().drive.failed())
      return Result::failure("arm: motor of " + name + ": " +
                             a.driven_.back().drive.failure_reason());
  }
  a.arm_kinetic_j_ = a.ode_->kinetic_energy_j();
  a.arm_potential_j_ = a.ode_->potential_energy_j();
  a.arm_initial_mechanical_j_ = a.arm_kinetic_j_ + a.arm_potential_j_;
  return Result::success(std::move(arm));
}

StepResult GearedOdeArm::fail(std::string why) {
  failed_ = true;
  failure_reason_ = std::move(why);
  return StepResult::failure(failure_reason_, t_s_);
}

StepResult GearedOdeArm::advance_to(double t_end_s, std::span<const VoltageProfile> voltages, VoltageHold hold) {
  if (failed_) return StepResult::failure(failure_reason_, t_s_);
  if (auto why = check_advance_inputs(t_s_, t_end_s, voltages, driven_.size())) return fail(*why);
  if (t_end_s == t_s_) return StepResult::success(t_s_);
  const double t0 = t_s_;
  const bool ramp = hold == VoltageHold::kRamp;
  ramp_from_.resize(driven_.size());
  step_voltages_.resize(driven_.size());
  for (std::size_t i = 0; i < driven_.size(); ++i) ramp_from_[i] = driven_[i].last_command;
  auto one_step = [&](double t_a, double t_b) {
    for (std::size_t i = 0; i < driven_.size(); ++i)
      step_voltages_[i] = step_voltage(ramp && driven_[i].ramp_ready, ramp_from_[i], voltages[i], t0, t_end_s, t_b);
    return step(t_a, t_b, step_voltages_, hold);
  };
  if (auto why = for_each_internal_step(t_s_, t_end_s, h_s_, one_step)) return fail(*why);
  return StepResult::success(t_s_);
}

bool GearedOdeArm::all_braked() const {
  return std::all_of(driven_.begin(), driven_.end(), [](const Driven& d) { return d.drive.braked(); });
}

bool GearedOdeArm::moving_joints_at_rest() const {
  return std::all_of(moving_joints_.begin(), moving_joints_.end(),
                     [this](std::size_t j) { return std::abs(ode_->rate_rad_s(j)) <= kRestRateRadS; });
}

std::optional<std::string> GearedOdeArm::step(double t_a_s, double t_b_s, std::span<const VoltageProfile> voltages, VoltageHold hold) {
  // A brake changed while the arm was at rest: weld what is now braked, free what was released.
  if (relock_pending_) {
    relock_pending_ = false;
    if (auto why = relock()) return *why + " at t = " + format_seconds(t_a_s);
  }
  // Not stepping what does not move: with every driven joint braked (the others are held) and
  // the arm come to rest, every servo target is constant and the bodies stay where they are, so
  // the step would change nothing but round-off; the time just passes. Releasing a brake
  // resumes the stepping from this state.
  if (locked_at_rest_) return std::nullopt;
  const double h = t_b_s - t_a_s;
  // 1. Motors over [t_a, t_b] with the voltage and the reflected load of the last step held.
  for (std::size_t i = 0; i < driven_.size(); ++i) {
    Driven& d = driven_[i];
    if (d.drive.braked()) continue;
    const double link_speed = d.drive.state().speed_rad_s / d.gear.ratio;
    const double factor = reflection_factor(d.gear, d.link_torque_n_m, link_speed);
    const double load = motor_load_torque_n_m(d.gear, d.link_torque_n_m, factor);
    // The caller's voltage: a constant is added to the compensation voltage and ramped with it
    // (the same constant at both ends); a function of time goes to the motor as the function.
    const VoltageProfile& command = voltages[i];
    double volts = command.is_constant() ? command.amplitude_v : 0.0;
    const VoltageProfile extra = command.is_constant() ? VoltageProfile{} : command;
    if (gravity_compensation_)
      volts += holding_voltage_v(d.drive.params(), d.gear, ode_->holding_torque_n_m(d.joint));
    const double work_before = d.drive.load_work_j();
    // The coupling inputs (the reflected load, the gravity-compensation voltage) change a little
    // at every step: they are held to first order (a ramp from the previous step's values), so
    // the motor's BDF history survives the step; a change of the caller's voltage is a real
    // jump and is held to zero order (CVODE restarts there). See plant::DcMotor::advance_to_ramped.
    const bool ramp = d.ramp_ready && (command == d.last_command ||
                                       (hold == VoltageHold::kRamp && command.is_constant() && d.last_command.is_constant()));
    const StepResult r = ramp ? d.drive.advance_to_ramped(t_b_s, volts, load, extra) : d.drive.advance_to(t_b_s, volts, load, extra);
    d.last_command = command;
    d.ramp_ready = true;
    if (!r) return "driven joint " + d.name + ": motor: " + r.reason;
    const double motor_work = d.drive.load_work_j() - work_before;
    const double link_work = link_side_work_j(motor_work, factor);
    gear_loss_j_ += motor_work - link_work;
    gear_output_work_j_ += link_work;
    // 2. The rigid gear: the link follows the motor.
    ode_->set_target_rad(d.joint, d.drive.state().angle_rad / d.gear.ratio);
  }
  // Braked and held joints keep the targets they were given (their lock angles).
  std::vector<double>& q_before = q_before_;   // a member: no allocation per step
  q_before.clear();
  for (std::size_t j : moving_joints_) q_before.push_back(ode_->position_rad(j));
  if (auto why = ode_->step(h)) return *why + " at t = " + format_seconds(t_b_s);

  for (std::size_t k = 0; k < moving_joints_.size(); ++k) {
    const std::size_t j = moving_joints_[k];
    const double work = ode_->last_step_work_j(j);
    const std::size_t di = driven_index_of_moving_[k];
    const bool driving = di != kNotDriven && !driven_[di].drive.braked();
    (driving ? drive_work_j_ : hold_work_j_) += work;
  }
  arm_kinetic_j_ = ode_->kinetic_energy_j();
  arm_potential_j_ = ode_->potential_energy_j() + potential_offset_j_;
  at_rest_ = moving_joints_at_rest();
  locked_at_rest_ = step_only_what_moves_ && at_rest_ && all_braked();

  for (std::size_t i = 0; i < driven_.size(); ++i) {
    Driven& d = driven_[i];
    // 3. This step's joint torque is the next step's load. A braked joint's is read when it is
    // released (set_braked): the motor takes over the torque the brake was holding.
    if (!d.drive.braked()) d.link_torque_n_m = ode_->drive_torque_n_m(d.joint);
    const double speed = link_speed_rad_s(i);
    note_speed(d.report, speed, d.speed_limit_rad_s);
    note_torque(d.report, d.link_torque_n_m, d.effort_limit_n_m);
    if (std::abs(speed) > kMaxLinkSpeedRadS || std::abs(d.link_torque_n_m) > kMaxDriveTorqueNm)
      return "joint " + d.name + " diverged (link speed " + number(speed) +
             " rad/s, drive torque " + number(d.link_torque_n_m) + " N m) at t = " +
             format_seconds(t_b_s);
    if (auto why = position_limit_crossing(d.name, d.lower_rad, d.upper_rad, t_a_s,
                                           q_before[d.moving_index],
                                           t_b_s, ode_->position_rad(d.joint)))
      return why;
  }
  return std::nullopt;
}

const std::string& GearedOdeArm::driven_joint_name(std::size_t i) const { return driven_[i].name; }

double GearedOdeArm::link_angle_rad(std::size_t i) const {
  return ode_->position_rad(driven_[i].joint);
}

double GearedOdeArm::link_speed_rad_s(std::size_t i) const {
  return driven_[i].drive.state().speed_rad_s / driven_[i].gear.ratio;
}

plant::DcMotorState GearedOdeArm::motor_state(std::size_t i) const {
  return driven_[i].drive.state();
}

double GearedOdeArm::gravity_torque_n_m(std::size_t i) const {
  return ode_->holding_torque_n_m(driven_[i].joint);
}

void GearedOdeArm::set_braked(std::size_t i, bool braked) {
  if (failed_) return;
  Driven& d = driven_[i];
  if (d.drive.braked() == braked) return;
  if (!braked) d.link_torque_n_m = ode_->drive_torque_n_m(d.joint);   // what the brake held
  d.drive.set_braked(braked, t_s_);
  d.ramp_ready = false;  // a released motor starts from rest with a zero-order step
  if (!braked) locked_at_rest_ = false;
  // Locked where it is now; on release the target follows the motor again from the next step.
  if (braked) ode_->set_target_rad(d.joint, ode_->position_rad(d.joint));
  // At rest, the ODE arm is rebuilt before the next step with the braked joints welded and the
  // released one free (point 6); in motion a braked joint stays a servo with a fixed target.
  if (at_rest_ && step_only_what_moves_) relock_pending_ = true;
}

std::optional<std::string> GearedOdeArm::relock() {
  const RobotDescription& r = ode_->robot();
  std::vector<double> q(r.joints.size(), 0.0);
  for (std::size_t j : moving_joints_) q[j] = ode_->position_rad(j);
  OdeArticulatedArm::Options options = ode_options_;
  options.locked_joints.clear();
  for (std::size_t k = 0; k < moving_joints_.size(); ++k) {
    const std::size_t di = driven_index_of_moving_[k];
    if (di == kNotDriven || driven_[di].drive.braked()) options.locked_joints.push_back(r.joints[moving_joints_[k]].name);
  }
  const double potential_before = ode_->potential_energy_j();
  const double kinetic_before = ode_->kinetic_energy_j();
  auto rebuilt = OdeArticulatedArm::build(r, q, options);
  if (!rebuilt) return "rebuilding the ODE arm with other joints locked: " + rebuilt.error;
  ode_ = std::move(*rebuilt.value);
  // Bodies welded to the base leave ODE's potential sum, and the new bodies start at rest: the
  // books keep the potential of the pose and count the kinetic energy left (below ~1e-12 J at
  // the rest threshold) as absorbed by the locks.
  potential_offset_j_ += potential_before - ode_->potential_energy_j();
  hold_work_j_ -= kinetic_before;
  arm_kinetic_j_ = ode_->kinetic_energy_j();
  arm_potential_j_ = ode_->potential_energy_j() + potential_offset_j_;
  return std::nullopt;
}

bool GearedOdeArm::braked(std::size_t i) const { return driven_[i].drive.braked(); }

ArmEnergyAccount GearedOdeArm::energy() const {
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
  e.gear_loss_j = gear_loss_j_;
  e.gear_output_work_j = gear_output_work_j_;
  e.drive_work_on_links_j = drive_work_j_;
  e.hold_work_on_links_j = hold_work_j_;
  e.arm_kinetic_j = arm_kinetic_j_;
  e.arm_potential_j = arm_potential_j_;
  e.arm_initial_mechanical_j = arm_initial_mechanical_j_;
  return e;
}

JointLimitReport GearedOdeArm::limit_report(std::size_t i) const { return driven_[i].report; }

std::optional<double> GearedOdeArm::joint_angle_rad(std::string_view joint) const {
  const auto j = robot().joint_index(joint);
  if (!j || !robot().joints[*j].moves()) return std::nullopt;
  return ode_->position_rad(*j);
}

std::optional<double> GearedOdeArm::joint_rate_rad_s(std::string_view joint) const {
  const auto j = robot().joint_index(joint);
  if (!j || !robot().joints[*j].moves()) return std::nullopt;
  return ode_->rate_rad_s(*j);
}

std::optional<Eigen::Isometry3d> GearedOdeArm::link_pose(std::string_view link) const {
  const auto l = robot().link_index(link);
  if (!l) return std::nullopt;
  return ode_->link_pose(*l);
}

double GearedOdeArm::drive_torque_n_m(std::size_t i) const { return driven_[i].link_torque_n_m; }

double GearedOdeArm::coupling_ratio_bound(std::size_t i) const {
  return driven_[i].coupling_ratio_bound;
}

}  // namespace bcisim::arm
