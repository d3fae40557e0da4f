#pragma once
// Paper 3's energy-efficient trajectory planner (Bhattacharyya et al., Section 2.1, eq. (2)-(7)):
// through via-points (theta_k, phi_k), k = 0..n, one cubic per joint and segment (eq. (2)), with
// the start angle, start velocity and end angle fixed by eq. (4) and the free coefficients
// (a3, b3) chosen by minimising
//   F_K(a3, b3) = integral_0^T E(theta(t), phi(t), thetadot(t), phidot(t)) dt      (eq. (7))
// by an optimiser (DE in the paper, PSO and IWO for comparison, Table 4), the integral by
// recursive adaptive Simpson quadrature. Segments are planned one after the other, greedily:
// segment k starts at rest for k = 0, otherwise with segment k-1's end velocity.
//
// What F_K is and is not: E contains the potential energy m g h (and the constant g H (m1 + m2)),
// so the time integral of E is neither the work done by the motors nor the energy drawn from a
// supply; its unit is J s (Table 4's "units of energy consumed" are these units, not joules).
// It is the paper's criterion as printed and we implement it as such. Two consequences: (i) H
// adds g H (m1 + m2) T to every segment's F_K without moving the optimum; (ii) the potential part
// rewards keeping the arm low for as long as possible, so the optimum tends to leave a segment
// fast (the end velocity is free and the next segment pays for it).
//
// Search box of (a3, b3) (the optimiser needs one, eq. (8) of the paper's DE), the same for both
// joints:
//   |a3|, |b3| <= k * S / T^3,   S = max(|dtheta| + |thetadot_0| T, |dphi| + |phidot_0| T, s_min),
// with dtheta, dphi the segment's angle changes and thetadot_0, phidot_0 its start velocities:
// a3 T^3 is the angle the cubic term contributes at t = T, so the cubic term may move a joint by
// up to k times the segment's angular scale S. One S for both joints because they are coupled
// (eq. (6)'s cross term): a joint that does not move in a segment still has its optimum away from
// a3 = 0 when the other moves. k = search_half_width_factor, default 20: the derived-energy
// optima along paper 3's Fig. 5 path have |a3| T^3 / S up to about 14 (the first segment from
// rest). s_min = min_search_scale_rad (default 1 deg) keeps the box open when nothing moves.
// With EnergyModel::kPrinted, whose E has no phidot^2 term (phi's speed enters only through the
// sign-indefinite cross term), F_K has several local minima in b3 and the best may lie on the
// box's edge: the box then decides the answer.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "models/control/bhattacharyya/cubic_segment.hpp"
#include "models/control/bhattacharyya/two_link_arm_model.hpp"
#include "models/numerics/adaptive_simpson.hpp"
#include "models/numerics/optimizer.hpp"

namespace bcisim::control::bhattacharyya {

// A pose of paper 3's arm; radians inside, degrees only through from_deg.
struct ArmPose {
  double theta_rad = 0.0;
  double phi_rad = 0.0;
  static ArmPose from_deg(double theta_deg, double phi_deg) {
    return {theta_deg * kPi / 180.0, phi_deg * kPi / 180.0};
  }
};

// Start of a segment (angles and velocities, eq. (4)'s a0, a1, b0, b1) and its end angles.
struct SegmentBoundary {
  ArmPose start;
  double start_theta_velocity_rad_s = 0.0;
  double start_phi_velocity_rad_s = 0.0;
  ArmPose end;
  double duration_s = 0.5;
  ArmCubicSegment segment(double a3_rad_s3, double b3_rad_s3) const;  // eq. (4)
};

// The quadrature of F_K: absolute tolerance 1e-9 J s (F_K of a 0.5 s segment of the default arm
// is about 20 J s, so about 5e-11 relative), at most 20000 integrand values per integral (MATLAB
// quad's default budget is 10000): far from the optimum, where a joint spins at hundreds of
// rad/s, E oscillates and the budget, not the tolerance, ends the refinement.
inline numerics::AdaptiveSimpsonOptions planner_quadrature_defaults() {
  numerics::AdaptiveSimpsonOptions o;
  o.absolute_tolerance = 1e-9;
  o.max_evaluations = 20000;
  return o;
}

// The joint limits a plan must keep (NOT in the paper, whose criterion is unconstrained). Left
// free, the optimum of eq. (7) swings the arm far and fast: the potential term rewards leaving
// a segment quickly (see the header comment), so along Fig. 5's path the unconstrained plans reach
// joint speeds near 300 deg/s, which no motor of the arm follows (bhattacharyya/planner's ODE
// arm). With `enforce`, the optimiser minimises the exact L1 penalty function
//   F_K(a3, b3) + penalty * sum over both joints (angle beyond [lower, upper] + speed beyond speed)
// with the excesses the cubic's exact extremes over [0, T] (CubicSegment::extremes): for a
// penalty above the constraint's Lagrange multiplier (F_K changes by a few J s per rad/s of peak
// speed here; the default is 1000 J s per rad or rad/s) its minimum is the constrained optimum.
// The defaults are those of robots/bhattacharyya_2dof.urdf: [0, 120] deg and 45 deg/s.
struct JointLimits {
  bool enforce = false;
  double lower_rad = 0.0;
  double upper_rad = 120.0 * kPi / 180.0;
  double speed_rad_s = 45.0 * kPi / 180.0;
  double penalty_J_s = 1000.0;  // per rad beyond an angle limit and per rad/s beyond the speed
  void validate() const;        // throws std::invalid_argument naming the field
};
// How far a segment goes beyond the limits (0 inside), both joints summed.
struct LimitExcess {
  double angle_rad = 0.0;
  double speed_rad_s = 0.0;
  bool within() const { return angle_rad == 0.0 && speed_rad_s == 0.0; }
};
LimitExcess limit_excess(const ArmCubicSegment& segment, const JointLimits& limits);

// F_K(a3, b3) of eq. (7) for one segment. Copies are cheap and share the evaluation counter.
class SegmentEnergyObjective {
 public:
  // Throws std::invalid_argument for an invalid geometry, quadrature options, boundary or limits.
  SegmentEnergyObjective(const TwoLinkArmGeometry& arm, EnergyModel model,
                         const SegmentBoundary& boundary,
                         const numerics::AdaptiveSimpsonOptions& quadrature =
                             planner_quadrature_defaults(),
                         const JointLimits& limits = {});

  // E(t) of the segment with coefficients (a3, b3), J.
  double energy_J(double a3_rad_s3, double b3_rad_s3, double t_s) const;
  // The quadrature of E over [0, T]: value in J s, integrand evaluations, tolerance met.
  numerics::QuadratureResult integrate(double a3_rad_s3, double b3_rad_s3) const;
  double energy_integral_J_s(double a3_rad_s3, double b3_rad_s3) const {
    return integrate(a3_rad_s3, b3_rad_s3).value;
  }
  // The optimiser's objective of x = (a3, b3): F_K, plus the limits' penalty when enforced.
  numerics::Objective as_objective() const;
  LimitExcess excess(double a3_rad_s3, double b3_rad_s3) const {
    return limit_excess(boundary_.segment(a3_rad_s3, b3_rad_s3), limits_);
  }

  const SegmentBoundary& boundary() const { return boundary_; }
  // Integrand evaluations and integrals (objective calls) so far, all copies together.
  std::int64_t integrand_evaluations() const { return counters_->integrand_evaluations; }
  std::int64_t integrals() const { return counters_->integrals; }

 private:
  struct Counters {
    std::int64_t integrand_evaluations = 0;
    std::int64_t integrals = 0;
  };
  TwoLinkArmGeometry arm_;
  EnergyModel model_;
  SegmentBoundary boundary_;
  numerics::AdaptiveSimpsonOptions quadrature_;
  JointLimits limits_;
  std::shared_ptr<Counters> counters_;
};

struct SearchBoxOptions {
  double search_half_width_factor = 20.0;            // k, > 0
  double min_search_scale_rad = 1.0 * kPi / 180.0;   // s_min, > 0
};
// The box of (a3, b3) for one segment, centred on (0, 0) (see the header comment).
numerics::SearchBounds segment_search_bounds(const SegmentBoundary& boundary,
                                             const SearchBoxOptions& options = {});

struct PlannerOptions {
  double segment_duration_s = 0.5;  // T; paper 3 issues one command per 500 ms window (Sec. 3)
  EnergyModel energy_model = EnergyModel::kDerived;
  numerics::AdaptiveSimpsonOptions quadrature = planner_quadrature_defaults();
  SearchBoxOptions search_box;
  JointLimits limits;  // not enforced unless asked (the paper's criterion is unconstrained)
};

using SegmentOptimizer = std::function<numerics::OptimizationResult(
    const numerics::Objective&, const numerics::SearchBounds&)>;

struct PlannedSegment {
  SegmentBoundary boundary;
  ArmCubicSegment segment;
  double a3_rad_s3 = 0.0;
  double b3_rad_s3 = 0.0;
  double energy_integral_J_s = 0.0;  // F_K at the chosen (a3, b3), recomputed by the planner
  LimitExcess limit_excess;          // of the chosen segment against PlannerOptions::limits
  bool quadrature_tolerance_met = true;
  numerics::SearchBounds search_bounds;
  numerics::OptimizationResult optimization;  // as the optimiser returned it
  std::int64_t integrand_evaluations = 0;     // E evaluations, the optimiser's and the final one
};

struct PlannedTrajectory {
  std::vector<PlannedSegment> segments;
  double total_energy_integral_J_s = 0.0;   // sum of the segments' F_K, J s
  std::int64_t total_objective_evaluations = 0;  // the optimisers' counts (Table 4's measure)
  std::int64_t total_integrand_evaluations = 0;
  int segments_beyond_limits = 0;  // segments with a nonzero limit_excess
  double duration_s() const;
  // theta, phi and their derivatives at t in [0, n T] (clamped; at a via-point the later segment).
  ArmMotion motion_at(double t_s) const;
};

// One segment: its (a3, b3) from the optimiser (clamped into the box), its F_K recomputed.
// Throws std::invalid_argument as plan_energy_trajectory does.
PlannedSegment plan_segment(const TwoLinkArmGeometry& arm, const SegmentBoundary& boundary, const PlannerOptions& options,
                            const SegmentOptimizer& optimizer);

// Plans via_points[0] -> via_points[1] -> ... (at rest at via_points[0]). The optimiser's best
// point is clamped into the box. Throws std::invalid_argument for fewer than 2 via-points, a
// non-finite via-point, an invalid geometry or options, or an optimiser returning a best point
// of the wrong size or a non-finite one.
PlannedTrajectory plan_energy_trajectory(const TwoLinkArmGeometry& arm,
                                         const std::vector<ArmPose>& via_points,
                                         const PlannerOptions& options,
                                         const SegmentOptimizer& optimizer);

// The baseline the planner is measured against (not in the paper): through the same via-points
// the classic rest-to-rest cubic on every segment, a3 = -2 dtheta / T^3 and b3 = -2 dphi / T^3 from
// rest (eq. (4) then gives a2 = 3 d / T^2 and zero end velocity), so the arm stops at every
// via-point. Each segment's F_K is eq. (7) at those coefficients; nothing is optimised (0
// objective evaluations). Throws std::invalid_argument as plan_energy_trajectory does.
PlannedTrajectory rest_to_rest_trajectory(const TwoLinkArmGeometry& arm,
                                          const std::vector<ArmPose>& via_points,
                                          const PlannerOptions& options);

}  // namespace bcisim::control::bhattacharyya
