#include "models/plant/dc_motor_params.hpp"

#include <cmath>

namespace bcisim::plant {

namespace {

std::optional<std::string> require(bool ok, const char* what) {
  if (ok) return std::nullopt;
  return std::string("invalid DcMotorParams: ") + what;
}

}  // namespace

std::optional<std::string> DcMotorParams::validate() const {
  const double all[] = {torque_constant, back_emf_constant, armature_resistance,
                        armature_inductance, rotor_inertia, viscous_friction};
  for (double v : all) {
    if (!std::isfinite(v)) return require(false, "every parameter must be finite");
  }
  if (auto e = require(torque_constant > 0.0, "torque_constant (K_T, N·m/A) must be > 0")) return e;
  if (auto e = require(back_emf_constant > 0.0, "back_emf_constant (K_E, V·s/rad) must be > 0"))
    return e;
  if (auto e = require(armature_resistance > 0.0, "armature_resistance (R_a, ohm) must be > 0"))
    return e;
  if (auto e = require(armature_inductance > 0.0, "armature_inductance (L_a, H) must be > 0"))
    return e;
  if (auto e = require(rotor_inertia > 0.0, "rotor_inertia (J_m, kg·m²) must be > 0")) return e;
  if (auto e = require(viscous_friction >= 0.0,
                       "viscous_friction (B_m, N·m·s/rad) must be >= 0"))
    return e;
  return std::nullopt;
}

}  // namespace bcisim::plant
