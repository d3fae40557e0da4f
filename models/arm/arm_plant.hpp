#pragma once
// The driven arm as the run loop sees it: a few driven joints, each behind a DC motor (eq. 18,
// Table I) and a gear, advanced over communication steps with the armature voltages held
// (DESIGN.md, "Continuous models"). Two implementations share this interface so a scenario can
// switch between them (`arm: none` / `arm: jaco_ode` / `arm: caremeal_ode`, see arm_factory.hpp):
//   MotorOnlyArm  (motor_only_arm.hpp)  the motors alone; link angle = motor angle / N, no load.
//   GearedOdeArm  (geared_ode_arm.hpp)  the motors coupled to an ODE articulated arm from URDF.
//
// Failures are values (plant::StepResult), never exceptions or aborts: a position limit reached,
// the motor's solver failing, a non-finite or absurd value. Once failed, every later
// advance_to() returns the same failure and the observable state stays at the last good point;
// no accessor ever returns NaN.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "models/plant/dc_motor.hpp"
#include "models/plant/step_result.hpp"
#include "models/plant/voltage_profile.hpp"

namespace bcisim::arm {

using plant::StepResult;
using plant::VoltageProfile;

// Energies since the start, J, summed over the driven joints. The books:
//   electrical_input = motor_stored_change + motor_resistive_loss + motor_viscous_loss
//                      + motor_brake_loss + gear_loss + arm_mechanical_change
//                      + hold_dissipation + residual
// with hold_dissipation = -hold_work_on_links (held and braked joints absorb energy).
// For `arm: none` the gear and arm terms are zero (the motors carry no load).
struct ArmEnergyAccount {
  double electrical_input_j = 0.0;      // Σ ∫ V i dt (commanded plus gravity-compensation volts)
  double motor_resistive_loss_j = 0.0;  // Σ ∫ R_a i² dt
  double motor_viscous_loss_j = 0.0;    // Σ ∫ B_m ω² dt
  double motor_stored_change_j = 0.0;   // Σ Δ(½ L_a i² + ½ J_m ω²)
  double motor_brake_loss_j = 0.0;      // motor energy dissipated when a brake stopped a motor
  double motor_load_work_j = 0.0;       // Σ ∫ τ_load ω dt: work the motors fed into the gears
  double gear_loss_j = 0.0;             // the (1 - η) share of the power through the gears
  double gear_output_work_j = 0.0;      // work the gears passed to the links (motor side's view)
  double drive_work_on_links_j = 0.0;   // Σ τ q' h of the driven joints as the arm applied it
  double hold_work_on_links_j = 0.0;    // Σ τ q' h of held and braked joints (<= 0: they absorb)
  double arm_kinetic_j = 0.0;           // now, all bodies
  double arm_potential_j = 0.0;         // now, m g z of all bodies (z = 0 at the base)
  double arm_initial_mechanical_j = 0.0;   // kinetic + potential at the start

  double arm_mechanical_change_j() const {
    return arm_kinetic_j + arm_potential_j - arm_initial_mechanical_j;
  }
  double residual_j() const {
    return electrical_input_j - motor_stored_change_j - motor_resistive_loss_j -
           motor_viscous_loss_j - motor_brake_loss_j - gear_loss_j - arm_mechanical_change_j() +
           hold_work_on_links_j;
  }
  // The explicit coupling's share of the residual: the gear's output as the motor saw it (with
  // the load torque of the previous step) minus the work the arm received.
  double coupling_mismatch_j() const { return gear_output_work_j - drive_work_on_links_j; }
};

// Per driven joint, against the URDF's <limit velocity effort>. Exceeding a speed or effort limit
// is reported, not a failure (the real Jaco's firmware would clamp; the BCI controller is what
// is under test, and a counter lets a metric flag it). Counted per internal step.
struct JointLimitReport {
  std::int64_t speed_limit_exceeded_steps = 0;
  double peak_speed_rad_s = 0.0;               // max |link speed| seen
  std::int64_t effort_limit_exceeded_steps = 0;   // GearedOdeArm only
  double peak_torque_n_m = 0.0;                // max |drive torque| seen (GearedOdeArm only)

  bool speed_limit_exceeded() const { return speed_limit_exceeded_steps > 0; }
  bool effort_limit_exceeded() const { return effort_limit_exceeded_steps > 0; }
};

// How advance_to() holds a joint's constant voltage over the interval (a profile that is a
// function of time is that function either way).
//   kZeroOrder  held: a DAC's staircase. A new value is a jump, and the motor's solver restarts.
//   kRamp       a causal first-order hold: the voltage ramps from the joint's previous value to
//               this one, reached at t_end_s, so a feedback command that moves a little at every
//               step (the meal cycle's joint servo) keeps the motor's BDF history; it arrives
//               half a step later on average than held. A joint at its first step, or braked or
//               released since its previous one, is held (there is nothing to ramp from).
enum class VoltageHold { kZeroOrder, kRamp };

class ArmPlant {
 public:
  virtual ~ArmPlant() = default;

  virtual std::size_t driven_joint_count() const = 0;
  virtual const std::string& driven_joint_name(std::size_t i) const = 0;
  // The arm-wide gear ratio (ArmOptions::gear_ratio); joint_gear_ratio(i) is joint i's own, which
  // differs where ArmOptions::joint_drives gives the joint a gear of its own.
  virtual double gear_ratio() const = 0;
  virtual double joint_gear_ratio(std::size_t i) const = 0;

  // Advances to t_end_s (s; computed by the caller from integer nanoseconds) with one armature
  // voltage per driven joint, a known function of time over the interval (plant::VoltageProfile:
  // a constant, held, or eq. (11)'s exponential). A joint whose profile equals its previous
  // step's goes on smoothly (its motor's solver keeps its history); a different profile is a jump
  // at time_s() (a restart). Intervals longer than the communication step h are split into equal
  // internal steps of at most h. t_end_s == time_s() is a no-op; t_end_s < time_s(), a wrong
  // number of voltages or a non-finite one fail.
  virtual StepResult advance_to(double t_end_s, std::span<const VoltageProfile> voltages, VoltageHold hold) = 0;
  StepResult advance_to(double t_end_s, std::span<const VoltageProfile> voltages) {
    return advance_to(t_end_s, voltages, VoltageHold::kZeroOrder);
  }
  // Constant voltages (V), held (or ramped, VoltageHold) over the interval.
  StepResult advance_to(double t_end_s, std::span<const double> voltages_v, VoltageHold hold = VoltageHold::kZeroOrder) {
    constant_voltages_.resize(voltages_v.size());
    for (std::size_t i = 0; i < voltages_v.size(); ++i) constant_voltages_[i] = VoltageProfile::constant(voltages_v[i]);
    return advance_to(t_end_s, std::span<const VoltageProfile>(constant_voltages_), hold);
  }
  virtual double time_s() const = 0;

  // Link side of driven joint i: angle (rad, the URDF's convention) and speed (rad/s).
  virtual double link_angle_rad(std::size_t i) const = 0;
  virtual double link_speed_rad_s(std::size_t i) const = 0;
  virtual plant::DcMotorState motor_state(std::size_t i) const = 0;
  // CVODE's counters of joint i's motor since the start (benchmarks report steps per simulated
  // second; bench_closed_loop).
  virtual plant::DcMotorSolverStats motor_solver_stats(std::size_t i) const = 0;

  // Torque, link side (N·m), that holds the current pose against gravity at joint i; 0 without
  // an arm. The gravity-compensation voltage is derived from it (GearedOdeArm).
  virtual double gravity_torque_n_m(std::size_t i) const = 0;

  // A braked joint is locked at its current angle and its motor is stopped: current and speed
  // are set to zero at once (the stored ½ L i² + ½ J ω² goes to motor_brake_loss) and the motor
  // ignores its voltage until released, as a power-off brake that also opens the drive would.
  // Releasing restarts the motor from rest at the same angle. No-op when already in that state
  // or failed.
  virtual void set_braked(std::size_t i, bool braked) = 0;
  virtual bool braked(std::size_t i) const = 0;

  virtual ArmEnergyAccount energy() const = 0;
  virtual JointLimitReport limit_report(std::size_t i) const = 0;

  virtual bool failed() const = 0;
  virtual const std::string& failure_reason() const = 0;   // empty unless failed()

 private:
  std::vector<VoltageProfile> constant_voltages_;   // advance_to(t, volts)'s profiles, reused
};

}  // namespace bcisim::arm
