#pragma once
// Helpers shared by the ArmPlant implementations: splitting a communication interval into
// internal steps, validating the held inputs, and locating a position-limit crossing inside a
// step (by linear interpolation of the joint angle, DESIGN.md "Continuous models": a crossing is
// stamped with its own time, not the step's).
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "models/arm/arm_plant.hpp"

namespace bcisim::arm {

// "%.9g s", the format DcMotor uses for times in its failure reasons.
std::string format_seconds(double t_s);

// Number of equal internal steps of at most h_s covering [t_s, t_end_s] (>= 1). The factor
// 1e-9 keeps an interval of exactly h (in floating point, 1e-3 may come out as h (1 + 1 ulp))
// in one step.
long internal_step_count(double t_s, double t_end_s, double h_s);

// End of internal step k of n over [t0_s, t_end_s]: computed from k, never accumulated; the
// last one is t_end_s exactly.
double internal_step_end(double t0_s, double t_end_s, long k, long n);

// advance_to()'s loop, shared by the arms: runs step(t_a, t_b) over the internal steps of
// [t_s, t_end_s] and moves t_s to each step's end; stops at the first step that returns a
// failure reason, and returns it (nothing when every step succeeded).
template <class Step>
std::optional<std::string> for_each_internal_step(double& t_s, double t_end_s, double h_s, Step&& step) {
  const double t0 = t_s;
  const long n = internal_step_count(t0, t_end_s, h_s);
  for (long k = 1; k <= n; ++k) {
    const double t_b = internal_step_end(t0, t_end_s, k, n);
    if (std::optional<std::string> why = step(t_s, t_b)) return why;
    t_s = t_b;
  }
  return std::nullopt;
}

// The voltage a driven joint gets for the internal step ending at t_b_s of advance_to() over
// [t0_s, t_end_s]: the caller's, or with VoltageHold::kRamp (ramp true) and both ends constant
// the point at t_b_s of the ramp from `previous` (at t0_s) to it (at t_end_s), computed from the
// times, never accumulated, and the caller's exactly at t_end_s.
VoltageProfile step_voltage(bool ramp, const VoltageProfile& previous, const VoltageProfile& target, double t0_s,
                            double t_end_s, double t_b_s);

// Why the inputs of advance_to() are unusable, or nothing.
std::optional<std::string> check_advance_inputs(double t_s, double t_end_s,
                                                std::span<const VoltageProfile> voltages,
                                                std::size_t driven_joint_count);

// If the joint went from q_a (at t_a) to q_b (at t_b) past lower or upper, the failure reason
// with the interpolated crossing time, e.g.
//   "joint j2n6s300_joint_2 reached its upper limit 2.35 rad at t = 3.14159265 s".
std::optional<std::string> position_limit_crossing(const std::string& joint, double lower_rad,
                                                   double upper_rad, double t_a_s, double q_a_rad,
                                                   double t_b_s, double q_b_rad);

// Updates the speed side of a report for one internal step.
void note_speed(JointLimitReport& report, double speed_rad_s, double limit_rad_s);
void note_torque(JointLimitReport& report, double torque_n_m, double limit_n_m);

}  // namespace bcisim::arm
