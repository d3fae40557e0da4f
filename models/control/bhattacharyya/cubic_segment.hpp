#pragma once
// The cubic joint trajectory between two via-points of paper 3 (Bhattacharyya et al., Section
// 2.1, eq. (2)-(4)):
//   theta(t) = a0 + a1 t + a2 t^2 + a3 t^3,   phi(t) = b0 + b1 t + b2 t^2 + b3 t^3,   0 <= t <= T.
//
// Our reading of eq. (3)-(4). Eq. (4) is unambiguous: for the segment leaving via-point i,
//   a0 = theta_i (start angle), a1 = thetadot_i (start velocity),
//   a2 = (theta_{i+1} - theta_i - thetadot_i T - a3 T^3) / T^2,
// and the same with b for phi. Substituting, theta(T) = theta_i + thetadot_i T + a2 T^2 + a3 T^3
// = theta_{i+1}: eq. (4) fixes the START ANGLE, the START VELOCITY and the END ANGLE at t = T,
// and leaves a3 free. The END VELOCITY, thetadot(T) = a1 + 2 a2 T + 3 a3 T^2, is not prescribed:
// it is whatever the chosen a3 gives, and it becomes the next segment's start velocity (the
// "continuity of angular velocity at every via-point" of the text). At the very first via-point
// the start velocity is zero ("At the initial point angular velocities are zero"). Eq. (3) as
// printed ("thetabar_i = theta_i - theta_{i-1} at t = T", a velocity equated with an angle
// difference, and segment indices shifted by one against eq. (4)) is garbled; we follow eq. (4),
// which is consistent with the text: three conditions, four unknowns, the fourth from eq. (7).
// Nothing forces the arm to stop at the last via-point.
namespace bcisim::control::bhattacharyya {

// Angle, angular velocity and angular acceleration of one joint at one instant.
struct JointMotion {
  double angle_rad = 0.0;
  double velocity_rad_s = 0.0;
  double acceleration_rad_s2 = 0.0;
};

class CubicSegment {
 public:
  CubicSegment() = default;  // the zero polynomial of duration 0, a placeholder
  // Eq. (4): c0 = start angle, c1 = start velocity, c3 = the free coefficient, c2 such that the
  // angle at t = duration_s is end_angle_rad. Throws std::invalid_argument for a non-finite
  // input or duration_s <= 0.
  static CubicSegment from_boundary(double start_angle_rad, double start_velocity_rad_s,
                                    double end_angle_rad, double duration_s,
                                    double cubic_coefficient_rad_s3);

  JointMotion at(double t_s) const;  // t from the segment's start; not clamped to [0, T]
  double duration_s() const { return duration_s_; }
  double c0_rad() const { return c0_; }
  double c1_rad_s() const { return c1_; }
  double c2_rad_s2() const { return c2_; }
  double c3_rad_s3() const { return c3_; }
  double end_velocity_rad_s() const { return at(duration_s_).velocity_rad_s; }

  // The extremes over [0, T], exact: the angle's at the ends and at the roots of the velocity
  // inside, the speed's at the ends and where the acceleration vanishes inside.
  struct Extremes {
    double min_angle_rad = 0.0;
    double max_angle_rad = 0.0;
    double max_speed_rad_s = 0.0;
  };
  Extremes extremes() const;

 private:
  CubicSegment(double c0, double c1, double c2, double c3, double duration_s)
      : c0_(c0), c1_(c1), c2_(c2), c3_(c3), duration_s_(duration_s) {}
  double c0_ = 0.0, c1_ = 0.0, c2_ = 0.0, c3_ = 0.0, duration_s_ = 0.0;
};

// Both joints of one segment (eq. (2)): theta with a0..a3, phi with b0..b3, same duration T.
struct ArmCubicSegment {
  CubicSegment theta;
  CubicSegment phi;
};

// Both joints of paper 3's arm at one instant.
struct ArmMotion {
  JointMotion theta;
  JointMotion phi;
};
inline ArmMotion motion_at(const ArmCubicSegment& segment, double t_s) {
  return {segment.theta.at(t_s), segment.phi.at(t_s)};
}

}  // namespace bcisim::control::bhattacharyya
