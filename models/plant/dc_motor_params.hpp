#pragma once
// Parameters of the armature-controlled DC motor of eq. (18), defaults from Table I of
// Rakshit et al. (2020). SI units throughout; the member name carries the physical meaning.
#include <optional>
#include <string>

namespace bcisim::plant {

struct DcMotorParams {
  double torque_constant = 0.06;        // K_T, N·m/A (Table I "mechanical gain")
  double back_emf_constant = 0.06;      // K_E, V·s/rad (Table I "electrical gain")
  double armature_resistance = 1.2;     // R_a, ohm
  double armature_inductance = 0.020;   // L_a, H
  double rotor_inertia = 6.2e-4;        // J_m, kg·m²
  double viscous_friction = 1e-4;       // B_m, N·m·s/rad

  // Preconditions of the model: every value finite; K_T, K_E, R_a, L_a, J_m > 0 (L_a and J_m
  // divide the state derivative of eq. (18)); B_m >= 0. Returns a human-readable reason for the
  // first violated precondition, or std::nullopt when the parameters are usable.
  // Note: the energy ledger of DcMotor balances only when K_T == K_E (SI units, lossless
  // electromechanical conversion); other values are allowed but the balance then has a residual.
  std::optional<std::string> validate() const;
};

}  // namespace bcisim::plant
