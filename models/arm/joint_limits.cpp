#include "models/arm/joint_limits.hpp"

#include "engine/kernel/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bcisim::arm {

std::string format_seconds(double t_s) { return kernel::format_double("%.9g s", t_s); }

long internal_step_count(double t_s, double t_end_s, double h_s) {
  const double n = std::ceil((t_end_s - t_s) / h_s * (1.0 - 1e-9));
  return std::max(1L, static_cast<long>(n));
}

double internal_step_end(double t0_s, double t_end_s, long k, long n) {
  if (k >= n) return t_end_s;
  return t0_s + (t_end_s - t0_s) * static_cast<double>(k) / static_cast<double>(n);
}

VoltageProfile step_voltage(bool ramp, const VoltageProfile& previous, const VoltageProfile& target, double t0_s,
                            double t_end_s, double t_b_s) {
  if (!ramp || !previous.is_constant() || !target.is_constant() || t_b_s >= t_end_s) return target;
  const double u = (t_b_s - t0_s) / (t_end_s - t0_s);
  return VoltageProfile::constant(previous.amplitude_v + (target.amplitude_v - previous.amplitude_v) * u);
}

std::optional<std::string> check_advance_inputs(double t_s, double t_end_s,
                                                std::span<const VoltageProfile> voltages,
                                                std::size_t driven_joint_count) {
  char buf[200];
  if (!std::isfinite(t_end_s)) return std::string("non-finite t_end");
  if (t_end_s < t_s)
    return "t_end " + format_seconds(t_end_s) + " is before the current time " +
           format_seconds(t_s);
  if (voltages.size() != driven_joint_count) {
    std::snprintf(buf, sizeof buf, "%zu voltages given for %zu driven joints", voltages.size(),
                  driven_joint_count);
    return std::string(buf);
  }
  for (std::size_t i = 0; i < voltages.size(); ++i) {
    if (!voltages[i].finite() || !std::isfinite(voltages[i].at(t_s)) || !std::isfinite(voltages[i].at(t_end_s))) {
      std::snprintf(buf, sizeof buf, "non-finite voltage for driven joint %zu", i);
      return std::string(buf) + " at t = " + format_seconds(t_s);
    }
  }
  return std::nullopt;
}

std::optional<std::string> position_limit_crossing(const std::string& joint, double lower_rad,
                                                   double upper_rad, double t_a_s, double q_a_rad,
                                                   double t_b_s, double q_b_rad) {
  const bool above = q_b_rad >= upper_rad;
  const bool below = q_b_rad <= lower_rad;
  if (!above && !below) return std::nullopt;
  const double limit = above ? upper_rad : lower_rad;
  // Linear interpolation inside the step; a joint that started on the limit is stamped t_a.
  double t_cross = t_a_s;
  if (q_b_rad != q_a_rad) {
    const double s = std::clamp((limit - q_a_rad) / (q_b_rad - q_a_rad), 0.0, 1.0);
    t_cross = t_a_s + s * (t_b_s - t_a_s);
  }
  return "joint " + joint + " reached its " + (above ? "upper" : "lower") + " limit " + kernel::format_double("%.9g rad", limit) +
         " at t = " + format_seconds(t_cross);
}

void note_speed(JointLimitReport& report, double speed_rad_s, double limit_rad_s) {
  const double s = std::abs(speed_rad_s);
  report.peak_speed_rad_s = std::max(report.peak_speed_rad_s, s);
  if (s > limit_rad_s) ++report.speed_limit_exceeded_steps;
}

void note_torque(JointLimitReport& report, double torque_n_m, double limit_n_m) {
  const double t = std::abs(torque_n_m);
  report.peak_torque_n_m = std::max(report.peak_torque_n_m, t);
  if (t > limit_n_m) ++report.effort_limit_exceeded_steps;
}

}  // namespace bcisim::arm
