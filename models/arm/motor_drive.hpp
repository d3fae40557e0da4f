#pragma once
// One driven joint's motor (plant::DcMotor, eq. 18) with the brake behaviour of ArmPlant:
// braking zeroes the motor's current and speed (its stored energy is booked as brake loss) and
// freezes it; releasing restarts it from rest. DcMotor has no state setter, so both are done by
// starting a new DcMotor at the same angle and time and keeping the old one's energy ledger.
#include <string>

#include "models/plant/dc_motor.hpp"

namespace bcisim::arm {

struct MotorDriveEnergy {
  double electrical_input_j = 0.0;
  double resistive_loss_j = 0.0;
  double viscous_loss_j = 0.0;
  double load_work_j = 0.0;
  double stored_change_j = 0.0;   // stored now - stored at the start
  double brake_loss_j = 0.0;      // stored energy destroyed by brakes
};

class MotorDrive {
 public:
  // Starts at rest (speed 0) at initial_angle_rad, with initial_current_a in the winding (a
  // drive that is already holding a load starts with its holding current).
  MotorDrive(const plant::DcMotorParams& params, const plant::SolverOptions& solver,
             double initial_angle_rad, double t0_s, double initial_current_a = 0.0);

  // Not braked: DcMotor::advance_to. Braked: the motor stays at rest; nothing is integrated.
  plant::StepResult advance_to(double t_end_s, double voltage_v, double load_torque_n_m);
  // The same with a first-order hold of the inputs (plant::DcMotor::advance_to_ramped).
  plant::StepResult advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m);
  // Both with a known function of time added to the voltage (plant::VoltageProfile).
  plant::StepResult advance_to(double t_end_s, double voltage_v, double load_torque_n_m, const plant::VoltageProfile& extra);
  plant::StepResult advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m, const plant::VoltageProfile& extra);
  void set_braked(bool braked, double t_s);
  bool braked() const { return braked_; }

  plant::DcMotorState state() const { return motor_.state(); }
  double load_work_j() const { return retired_.load_work_j + motor_.energy().load_work_j; }
  MotorDriveEnergy energy() const;
  // CVODE's counters summed over the motor's life (across the restarts of set_braked()).
  plant::DcMotorSolverStats solver_stats() const;
  const plant::DcMotorParams& params() const { return params_; }
  bool failed() const { return motor_.failed(); }
  const std::string& failure_reason() const { return motor_.failure_reason(); }

 private:
  void restart_at_rest(double t_s);

  plant::DcMotorParams params_;
  plant::SolverOptions solver_;
  plant::DcMotor motor_;
  MotorDriveEnergy retired_;       // ledgers of motors replaced by restart_at_rest()
  plant::DcMotorSolverStats retired_stats_;   // and their solver counters
  bool braked_ = false;
};

}  // namespace bcisim::arm
