#pragma once
// The armature-controlled DC motor of eq. (18) (Rakshit et al. 2020), integrated by CVODE:
//
//   L_a di/dt = V - R_a i - K_E ω          (armature circuit)
//   J_m dω/dt = K_T i - B_m ω - τ_load     (rotor)
//   dθ/dt     = ω
//
// State y = (i [A], ω [rad/s], θ [rad]). BDF with a dense direct linear solver and the analytic
// Jacobian (the motor block is constant because eq. (18) is linear). Inputs are zero-order held
// over each communication step.
//
// Time handling (DESIGN.md, "Motor and arm"): the caller computes t_end from integer nanoseconds
// and passes seconds; DcMotor never accumulates time. Every advance_to() re-arms the stop time
// with CVodeSetStopTime(t_end), so CVODE never integrates past the communication point, and a
// jump of the held voltage or load (a discontinuity of the right-hand side) triggers CVodeReInit
// so the BDF history is not carried across the jump. Without a jump the history is kept (faster).
//
// Energy ledger: four augmented states (∫V i, ∫R i², ∫B ω², ∫τ ω dt) rather than quadratures.
// Quadratures (CVodeQuadInit) exist only in CVODES; the project links plain CVODE, and linking
// both would clash (same symbol names). Augmented states take part in the error test, so the
// ledger is as accurate as the motor state; the cost is a 7x7 instead of 3x3 dense Newton matrix
// (still analytic: the ledger rows are V, 2 R i, 2 B ω, τ; its columns are zero).
#include <memory>
#include <string>

#include "models/plant/dc_motor_params.hpp"
#include "models/plant/solver_options.hpp"
#include "models/plant/step_result.hpp"
#include "models/plant/voltage_profile.hpp"

namespace bcisim::plant {

struct DcMotorState {
  double current_a = 0.0;     // armature current i, A
  double speed_rad_s = 0.0;   // rotor speed ω, rad/s
  double angle_rad = 0.0;     // rotor angle θ, rad
};

// Energies since construction, J. With K_T == K_E the books balance:
//   electrical_input = Δmagnetic + Δkinetic + resistive_loss + viscous_loss + load_work.
struct EnergyLedger {
  double electrical_input_j = 0.0;   // ∫ V i dt
  double resistive_loss_j = 0.0;     // ∫ R_a i² dt
  double viscous_loss_j = 0.0;       // ∫ B_m ω² dt
  double load_work_j = 0.0;          // ∫ τ_load ω dt (work done on the load)
  double magnetic_stored_j = 0.0;    // ½ L_a i² now
  double kinetic_stored_j = 0.0;     // ½ J_m ω² now
  double initial_stored_j = 0.0;     // ½ L_a i0² + ½ J_m ω0² at construction

  // electrical_input - (stored now - stored at start) - losses - load work, J.
  double balance_residual_j() const {
    return electrical_input_j - (magnetic_stored_j + kinetic_stored_j - initial_stored_j) -
           resistive_loss_j - viscous_loss_j - load_work_j;
  }
};

// Work counters, accumulated across CVodeReInit (which resets CVODE's own counters).
struct DcMotorSolverStats {
  long steps = 0;              // CVODE internal steps
  long rhs_evaluations = 0;    // right-hand side evaluations (excluding finite differences: none)
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long reinitializations = 0;  // CVodeReInit calls (held input jumps)

  DcMotorSolverStats& operator+=(const DcMotorSolverStats& o) {
    steps += o.steps;
    rhs_evaluations += o.rhs_evaluations;
    jacobian_evaluations += o.jacobian_evaluations;
    error_test_failures += o.error_test_failures;
    reinitializations += o.reinitializations;
    return *this;
  }
};

// Before the first advance_to() the held input is 0 V and 0 N·m, so a first call with another
// input counts as a jump (one CVodeReInit). A moved-from DcMotor may only be destroyed or
// assigned to (advance_to() on it returns a failure; the other accessors must not be called).
class DcMotor {
 public:
  // Invalid parameters or options do not throw: the motor starts in the failed state and every
  // advance_to() returns the validation reason. t0_s is the start time, s.
  explicit DcMotor(const DcMotorParams& params = {}, const SolverOptions& options = {},
                   const DcMotorState& initial = {}, double t0_s = 0.0);
  ~DcMotor();
  DcMotor(DcMotor&&) noexcept;
  DcMotor& operator=(DcMotor&&) noexcept;
  DcMotor(const DcMotor&) = delete;
  DcMotor& operator=(const DcMotor&) = delete;

  // Integrates from the current time to t_end_s with voltage_v (V) and load_torque_n_m (N·m)
  // held constant. t_end_s == time_s() is a no-op success; t_end_s < time_s() is a failure.
  // Non-finite inputs, solver failures and non-finite states are failures; once failed, every
  // later call returns the same failure (the state is left at the last good communication point).
  StepResult advance_to(double t_end_s, double voltage_v, double load_torque_n_m = 0.0);
  // The same with a known function of time added to the held voltage (voltage_profile.hpp): the
  // armature sees voltage_v + extra.at(t). A profile different from the previous call's is a
  // jump, like a different held value.
  StepResult advance_to(double t_end_s, double voltage_v, double load_torque_n_m, const VoltageProfile& extra);

  // First-order hold: the inputs ramp linearly from the values in effect at time_s() (those the
  // previous call ended with) to voltage_v and load_torque_n_m at t_end_s. The inputs stay
  // continuous in time, so the BDF history is kept (no CVodeReInit): for a co-simulated input
  // that changes a little at every communication step (an arm's reaction torque, a gravity-
  // compensation voltage), restarting at every step is most of the cost. A later zero-order
  // advance_to() whose held value differs from the ramp's end is a jump, and restarts.
  StepResult advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m);
  // The same with a known function of time added to the ramped voltage. With the previous call's
  // profile the input stays smooth (no restart); with another one the profile jumps at time_s(),
  // and the step is a zero-order one at the new values (a restart).
  StepResult advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m, const VoltageProfile& extra);

  double time_s() const;
  DcMotorState state() const;
  EnergyLedger energy() const;
  DcMotorSolverStats stats() const;
  const DcMotorParams& params() const;
  bool failed() const;
  const std::string& failure_reason() const;   // empty unless failed()

 private:
  StepResult advance(double t_end_s, double voltage_v, double load_torque_n_m, bool ramped, const VoltageProfile& extra);

  struct Impl;
  std::unique_ptr<Impl> impl_;   // heap-pinned: CVODE keeps a pointer to it as user data
};

}  // namespace bcisim::plant
