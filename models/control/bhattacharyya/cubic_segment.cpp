#include "models/control/bhattacharyya/cubic_segment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bcisim::control::bhattacharyya {

CubicSegment CubicSegment::from_boundary(double start_angle_rad, double start_velocity_rad_s,
                                         double end_angle_rad, double duration_s,
                                         double cubic_coefficient_rad_s3) {
  if (!std::isfinite(start_angle_rad) || !std::isfinite(start_velocity_rad_s) ||
      !std::isfinite(end_angle_rad) || !std::isfinite(cubic_coefficient_rad_s3)) {
    throw std::invalid_argument("cubic segment: angles, velocity and a3 must be finite");
  }
  if (!std::isfinite(duration_s) || !(duration_s > 0.0)) {
    throw std::invalid_argument("cubic segment: duration must be finite and > 0 s, got " +
                                std::to_string(duration_s));
  }
  const double t = duration_s;
  // Eq. (4): a2 = (theta_{i+1} - theta_i - thetadot_i T - a3 T^3) / T^2.
  const double c2 = (end_angle_rad - start_angle_rad - start_velocity_rad_s * t -
                     cubic_coefficient_rad_s3 * t * t * t) /
                    (t * t);
  return CubicSegment(start_angle_rad, start_velocity_rad_s, c2, cubic_coefficient_rad_s3, t);
}

JointMotion CubicSegment::at(double t_s) const {
  const double t = t_s;
  // Horner's scheme for eq. (2) and its two derivatives.
  return {c0_ + t * (c1_ + t * (c2_ + t * c3_)), c1_ + t * (2.0 * c2_ + t * 3.0 * c3_),
          2.0 * c2_ + 6.0 * c3_ * t};
}

CubicSegment::Extremes CubicSegment::extremes() const {
  const double t_end = duration_s_;
  const JointMotion start = at(0.0);
  const JointMotion end = at(t_end);
  Extremes e{std::min(start.angle_rad, end.angle_rad), std::max(start.angle_rad, end.angle_rad),
             std::max(std::abs(start.velocity_rad_s), std::abs(end.velocity_rad_s))};
  auto consider_angle_at = [&](double t) {
    if (!(t > 0.0 && t < t_end)) return;
    const double q = at(t).angle_rad;
    e.min_angle_rad = std::min(e.min_angle_rad, q);
    e.max_angle_rad = std::max(e.max_angle_rad, q);
  };
  // Velocity c1 + 2 c2 t + 3 c3 t^2 = 0.
  const double qa = 3.0 * c3_, qb = 2.0 * c2_, qc = c1_;
  if (qa != 0.0) {
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      // The numerically stable pair of roots.
      const double root = std::sqrt(disc);
      const double q = -0.5 * (qb + (qb >= 0.0 ? root : -root));
      if (q != 0.0) {
        consider_angle_at(q / qa);
        consider_angle_at(qc / q);
      } else {
        consider_angle_at(0.0);  // qb = qc = 0: the only root is t = 0, an end
      }
    }
  } else if (qb != 0.0) {
    consider_angle_at(-qc / qb);
  }
  // Acceleration 2 c2 + 6 c3 t = 0.
  if (c3_ != 0.0) {
    const double t = -c2_ / (3.0 * c3_);
    if (t > 0.0 && t < t_end) e.max_speed_rad_s = std::max(e.max_speed_rad_s, std::abs(at(t).velocity_rad_s));
  }
  return e;
}

}  // namespace bcisim::control::bhattacharyya
