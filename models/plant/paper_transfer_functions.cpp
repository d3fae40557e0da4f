#include "models/plant/paper_transfer_functions.hpp"

namespace bcisim::plant {

TransferFunction dc_motor_transfer_function(const DcMotorParams& p) {
  const double s3 = p.armature_inductance * p.rotor_inertia;
  const double s2 = p.armature_inductance * p.viscous_friction +
                    p.armature_resistance * p.rotor_inertia;
  const double s1 = p.torque_constant * p.back_emf_constant +
                    p.armature_resistance * p.viscous_friction;
  return TransferFunction(make_polynomial({p.torque_constant}),
                          make_polynomial({0.0, s1, s2, s3}));
}

TransferFunction rounded_eq20_motor_transfer_function() {
  return TransferFunction(make_polynomial({16.13}), make_polynomial({0.0, 1.0, 0.201, 0.0033}));
}

TransferFunction p300_controller_transfer_function(double v0_gain, double lambda_per_s,
                                                   double delta_t_s) {
  // Numerator v0 ΔT (s + λ); denominator s + λ + 1/(2ΔT).
  return TransferFunction(
      make_polynomial({v0_gain * delta_t_s * lambda_per_s, v0_gain * delta_t_s}),
      make_polynomial({lambda_per_s + 1.0 / (2.0 * delta_t_s), 1.0}));
}

TransferFunction paper_open_loop_without_gain(const DcMotorParams& params, double lambda_per_s,
                                              double delta_t_s) {
  return series(p300_controller_transfer_function(1.0, lambda_per_s, delta_t_s),
                dc_motor_transfer_function(params));
}

}  // namespace bcisim::plant
