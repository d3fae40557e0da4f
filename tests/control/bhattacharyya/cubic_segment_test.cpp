// Paper 3's cubic segments (models/control/bhattacharyya/cubic_segment.hpp, eq. (2)-(4)): start
// angle and velocity, end angle at t = T for any a3, the end velocity it leaves free, and the
// derivatives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/control/bhattacharyya/cubic_segment.hpp"

namespace bcisim::control::bhattacharyya {
namespace {

TEST(CubicSegment, MeetsEquationFourBoundaryConditionsForAnyA3) {
  const double q0 = 0.35, v0 = -0.8, q1 = 1.05, T = 0.5;
  for (const double a3 : {-40.0, -3.0, 0.0, 2.5, 100.0}) {
    const CubicSegment s = CubicSegment::from_boundary(q0, v0, q1, T, a3);
    EXPECT_DOUBLE_EQ(s.at(0.0).angle_rad, q0);
    EXPECT_DOUBLE_EQ(s.at(0.0).velocity_rad_s, v0);
    EXPECT_NEAR(s.at(T).angle_rad, q1, 1e-14);
    EXPECT_DOUBLE_EQ(s.c3_rad_s3(), a3);
    // Eq. (4): a2 = (q1 - q0 - v0 T - a3 T^3) / T^2.
    EXPECT_NEAR(s.c2_rad_s2(), (q1 - q0 - v0 * T - a3 * T * T * T) / (T * T), 1e-12);
    // The end velocity is free: a1 + 2 a2 T + 3 a3 T^2, different for every a3.
    EXPECT_NEAR(s.end_velocity_rad_s(), v0 + 2.0 * s.c2_rad_s2() * T + 3.0 * a3 * T * T, 1e-12);
    // Velocity and acceleration are the derivatives of the angle.
    for (const double t : {0.1, 0.27, 0.44}) {
      const double h = 1e-5;
      EXPECT_NEAR(s.at(t).velocity_rad_s, (s.at(t + h).angle_rad - s.at(t - h).angle_rad) / (2 * h),
                  1e-7 * (1.0 + std::abs(a3)));
      EXPECT_NEAR(s.at(t).acceleration_rad_s2,
                  (s.at(t + h).velocity_rad_s - s.at(t - h).velocity_rad_s) / (2 * h),
                  1e-6 * (1.0 + std::abs(a3)));
    }
  }
}

TEST(CubicSegment, RestToRestCubicIsTheSpecialA3) {
  // a3 = -2 (q1 - q0) / T^3 from rest gives the classic rest-to-rest cubic: a2 = 3 (q1 - q0) / T^2
  // and zero end velocity.
  const double q0 = 0.2, q1 = 0.9, T = 0.8;
  const CubicSegment s = CubicSegment::from_boundary(q0, 0.0, q1, T, -2.0 * (q1 - q0) / (T * T * T));
  EXPECT_NEAR(s.c2_rad_s2(), 3.0 * (q1 - q0) / (T * T), 1e-12);
  EXPECT_NEAR(s.end_velocity_rad_s(), 0.0, 1e-12);
  EXPECT_NEAR(s.at(T / 2).angle_rad, 0.5 * (q0 + q1), 1e-14);
}

// The exact extremes over [0, T] against a dense sampling of the same cubic (the sampled ones can
// only be inside the exact ones, and come within the sampling's resolution of them).
TEST(CubicSegment, ExtremesAreThoseOfADenseSampling) {
  const double T = 0.5;
  int interior_angle_extremes = 0, interior_speed_extremes = 0;
  for (const double v0 : {-0.9, 0.0, 0.785}) {
    for (const double dq : {-0.17, 0.0, 0.17}) {
      for (const double a3 : {-60.0, -8.0, -2.72, 0.0, 3.0, 45.0}) {  // -2.72: rest to rest over 0.17 rad
        const CubicSegment s = CubicSegment::from_boundary(0.6, v0, 0.6 + dq, T, a3);
        const CubicSegment::Extremes e = s.extremes();
        double lo = s.at(0).angle_rad, hi = lo, speed = 0.0;
        constexpr int kSamples = 20000;
        for (int k = 0; k <= kSamples; ++k) {
          const JointMotion m = s.at(T * k / kSamples);
          lo = std::min(lo, m.angle_rad);
          hi = std::max(hi, m.angle_rad);
          speed = std::max(speed, std::abs(m.velocity_rad_s));
        }
        // Within h / 2 of an interior extreme (h = T / 20000) the sampled angle misses it by at most
        // |q''| h^2 / 8 (v = 0 there), the sampled speed by at most |q'''| h^2 / 8; the acceleration
        // is linear in t, so its largest magnitude is at an end.
        const double h = T / kSamples;
        const double max_acceleration = std::max(std::abs(s.at(0).acceleration_rad_s2), std::abs(s.at(T).acceleration_rad_s2));
        const double angle_bound = max_acceleration * h * h / 8.0 + 1e-14;
        const double speed_bound = 6.0 * std::abs(a3) * h * h / 8.0 + 1e-14;
        EXPECT_LE(e.min_angle_rad, lo + 1e-15);
        EXPECT_GE(e.max_angle_rad, hi - 1e-15);
        EXPECT_LE(speed, e.max_speed_rad_s + 1e-15);
        EXPECT_NEAR(e.min_angle_rad, lo, angle_bound);
        EXPECT_NEAR(e.max_angle_rad, hi, angle_bound);
        EXPECT_NEAR(e.max_speed_rad_s, speed, speed_bound);
        const double ends_lo = std::min(s.at(0).angle_rad, s.at(T).angle_rad);
        interior_angle_extremes += e.min_angle_rad < ends_lo - 1e-6;
        interior_speed_extremes +=
            e.max_speed_rad_s > std::max(std::abs(v0), std::abs(s.end_velocity_rad_s())) + 1e-6;
      }
    }
  }
  // The cases include extremes inside the segment, not only at its ends.
  EXPECT_GT(interior_angle_extremes, 5);
  EXPECT_GE(interior_speed_extremes, 2);
}

TEST(CubicSegment, RefusesBadInput) {
  EXPECT_THROW(CubicSegment::from_boundary(0.0, 0.0, 1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CubicSegment::from_boundary(0.0, 0.0, 1.0, -1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CubicSegment::from_boundary(NAN, 0.0, 1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CubicSegment::from_boundary(0.0, 0.0, 1.0, 1.0, INFINITY), std::invalid_argument);
}

}  // namespace
}  // namespace bcisim::control::bhattacharyya
