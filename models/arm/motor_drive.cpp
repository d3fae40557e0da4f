#include "models/arm/motor_drive.hpp"

namespace bcisim::arm {

MotorDrive::MotorDrive(const plant::DcMotorParams& params, const plant::SolverOptions& solver,
                       double initial_angle_rad, double t0_s, double initial_current_a)
    : params_(params),
      solver_(solver),
      motor_(params, solver, plant::DcMotorState{initial_current_a, 0.0, initial_angle_rad},
             t0_s) {}

plant::StepResult MotorDrive::advance_to(double t_end_s, double voltage_v,
                                         double load_torque_n_m) {
  if (motor_.failed()) return plant::StepResult::failure(motor_.failure_reason(), motor_.time_s());
  if (braked_) return plant::StepResult::success(t_end_s);
  return motor_.advance_to(t_end_s, voltage_v, load_torque_n_m);
}

plant::StepResult MotorDrive::advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m) {
  if (motor_.failed()) return plant::StepResult::failure(motor_.failure_reason(), motor_.time_s());
  if (braked_) return plant::StepResult::success(t_end_s);
  return motor_.advance_to_ramped(t_end_s, voltage_v, load_torque_n_m);
}

plant::StepResult MotorDrive::advance_to(double t_end_s, double voltage_v, double load_torque_n_m,
                                         const plant::VoltageProfile& extra) {
  if (motor_.failed()) return plant::StepResult::failure(motor_.failure_reason(), motor_.time_s());
  if (braked_) return plant::StepResult::success(t_end_s);
  return motor_.advance_to(t_end_s, voltage_v, load_torque_n_m, extra);
}

plant::StepResult MotorDrive::advance_to_ramped(double t_end_s, double voltage_v, double load_torque_n_m,
                                                const plant::VoltageProfile& extra) {
  if (motor_.failed()) return plant::StepResult::failure(motor_.failure_reason(), motor_.time_s());
  if (braked_) return plant::StepResult::success(t_end_s);
  return motor_.advance_to_ramped(t_end_s, voltage_v, load_torque_n_m, extra);
}

void MotorDrive::set_braked(bool braked, double t_s) {
  if (braked == braked_ || motor_.failed()) return;
  braked_ = braked;
  restart_at_rest(t_s);
}

void MotorDrive::restart_at_rest(double t_s) {
  const plant::EnergyLedger e = motor_.energy();
  const double stored_now = e.magnetic_stored_j + e.kinetic_stored_j;
  retired_.electrical_input_j += e.electrical_input_j;
  retired_.resistive_loss_j += e.resistive_loss_j;
  retired_.viscous_loss_j += e.viscous_loss_j;
  retired_.load_work_j += e.load_work_j;
  retired_.stored_change_j += stored_now - e.initial_stored_j;
  // The stop turns the stored energy into heat in the brake (and the shorted winding).
  retired_.brake_loss_j += stored_now;
  retired_.stored_change_j -= stored_now;
  retired_stats_ += motor_.stats();
  const double angle_rad = motor_.state().angle_rad;
  motor_ = plant::DcMotor(params_, solver_, plant::DcMotorState{0.0, 0.0, angle_rad}, t_s);
}

MotorDriveEnergy MotorDrive::energy() const {
  const plant::EnergyLedger e = motor_.energy();
  MotorDriveEnergy out = retired_;
  out.electrical_input_j += e.electrical_input_j;
  out.resistive_loss_j += e.resistive_loss_j;
  out.viscous_loss_j += e.viscous_loss_j;
  out.load_work_j += e.load_work_j;
  out.stored_change_j += e.magnetic_stored_j + e.kinetic_stored_j - e.initial_stored_j;
  return out;
}

plant::DcMotorSolverStats MotorDrive::solver_stats() const {
  plant::DcMotorSolverStats s = retired_stats_;
  s += motor_.stats();
  return s;
}

}  // namespace bcisim::arm
