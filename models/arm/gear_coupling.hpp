#pragma once
// The gear between a DC motor (eq. 18) and a link: a rigid reduction of ratio N with a
// direction-dependent efficiency η. Kinematics are exact: θ_link = θ_motor / N, ω_link =
// ω_motor / N. Torque is reflected with a loss that always opposes the power flow,
// τ_load = f τ_link / N, f the reflection factor:
//   motor drives the link  (τ_link·ω_link > 0):  f = 1/η; the link gets η of P_motor
//   link back-drives motor (τ_link·ω_link < 0):  f = η;   the motor gets η of P_link
// where τ_link is the torque the gear applies to the link (positive along the joint axis) and
// τ_load the torque the gear asks of the motor shaft (the τ_load of eq. 18's rotor equation).
// The gear dissipates the share of the power passing through it that f says, so the energy
// books close (ArmEnergyAccount).
//
// Standstill: f goes linearly to 1 as the link speed in the torque's direction,
// u = ω_link sign(τ_link), goes to zero within the band kStandstillBandRadS:
//   f(u) = 1 + (1/η - 1) min(u / b, 1)  (u >= 0),   f(u) = 1 - (1 - η) min(-u / b, 1)  (u < 0).
// At rest no power passes and the motor holds the link with τ_link / N exactly (a real gear at
// rest holds any torque between the two forms by friction; the band is the usual regularisation
// of that switch). Every f in the band lies between the two forms and on the lossy side of 1,
// so the gear never creates energy. The band replaced a switch at |ω| = 1e-6 rad/s between the
// driving form (inside) and the measured one: with the explicit coupling's one-step delay, an
// arm held at rest under gravity compensation chattered through it for ever (link speeds of
// ±1e-4 rad/s at a period of about 5 ms, every flip a load jump of (1/η - η) τ_link / N), which
// cost CVODE 24 steps per millisecond instead of one (issue 16). In the band f is a damper of
// slope (1/η - 1) |τ_link| / (N² b) at the motor shaft, 0.06 N·m·s/rad for the Jaco's elbow
// (13.6 N·m): with the coupling's one-step delay it multiplies a speed error by
// 1 - slope h / J_m ≈ 0.9 per 1 ms step (J_m = 6.2e-4 kg·m², Table I), well damped.
//
// Defaults: N = 160 is the Jaco2's transmission ratio (REFERENCE.md, "Jaco j2n6s300"). Kinova
// publishes no gearbox efficiency; η = 0.9 is an assumption, at the optimistic end of what
// strain-wave and planetary reductions of this ratio are usually credited with (roughly 0.7 to
// 0.9 at rated load). It is an option (ArmOptions::gear_efficiency); with η = 1 the gear is
// lossless.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "models/plant/dc_motor_params.hpp"

namespace bcisim::arm {

struct GearParams {
  double ratio = 160.0;       // N, motor turns per link turn (dimensionless)
  double efficiency = 0.9;    // η in (0, 1]

  std::optional<std::string> validate() const {
    if (!std::isfinite(ratio) || ratio <= 0.0) return std::string("gear_ratio must be > 0");
    if (!std::isfinite(efficiency) || efficiency <= 0.0 || efficiency > 1.0)
      return std::string("gear_efficiency must be in (0, 1]");
    return std::nullopt;
  }
};

// Link speed over which the reflection factor goes from 1 to its driving or back-driven value,
// rad/s: 1e-3 rad/s is 0.16 % of the Jaco's joint speed limit (0.63 rad/s) and a tenth of the link
// speed at eq. (11)'s stop threshold (0.1 V, about 0.01 rad/s).
inline constexpr double kStandstillBandRadS = 1e-3;

// f of the band above (dimensionless, in [η, 1/η]).
inline double reflection_factor(const GearParams& g, double link_torque_n_m, double link_speed_rad_s) {
  const double u = link_torque_n_m >= 0.0 ? link_speed_rad_s : -link_speed_rad_s;
  const double x = std::min(std::abs(u) / kStandstillBandRadS, 1.0);
  return u >= 0.0 ? 1.0 + (1.0 / g.efficiency - 1.0) * x : 1.0 - (1.0 - g.efficiency) * x;
}

// τ_load on the motor shaft for a link torque, N·m.
inline double motor_load_torque_n_m(const GearParams& g, double link_torque_n_m, double factor) {
  return link_torque_n_m * factor / g.ratio;
}

// Work reaching the link side for a work `motor_work_j` = ∫ τ_load ω_motor dt at the motor side
// with the factor f held: motor_work_j / f (driving, f = 1/η: η of it; back-driven, f = η, the
// link gave |motor_work_j| / η). The difference is the gear's loss, >= 0.
inline double link_side_work_j(double motor_work_j, double factor) { return motor_work_j / factor; }

// Armature voltage that holds a link torque at standstill: at ω = 0, eq. (18) gives i = V / R_a
// and the rotor balances K_T i = τ_load = τ_link / N (f = 1 at rest), so V = R_a τ_link / (N K_T).
inline double holding_voltage_v(const plant::DcMotorParams& m, const GearParams& g,
                                 double link_torque_n_m) {
  return m.armature_resistance * link_torque_n_m / (g.ratio * m.torque_constant);
}

}  // namespace bcisim::arm
