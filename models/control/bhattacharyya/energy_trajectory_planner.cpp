#include "models/control/bhattacharyya/energy_trajectory_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bcisim::control::bhattacharyya {

namespace {

bool finite_pose(const ArmPose& p) { return std::isfinite(p.theta_rad) && std::isfinite(p.phi_rad); }

void validate_boundary(const SegmentBoundary& b) {
  if (!finite_pose(b.start) || !finite_pose(b.end) || !std::isfinite(b.start_theta_velocity_rad_s) ||
      !std::isfinite(b.start_phi_velocity_rad_s)) {
    throw std::invalid_argument("energy trajectory: segment angles and velocities must be finite");
  }
  if (!std::isfinite(b.duration_s) || !(b.duration_s > 0.0)) {
    throw std::invalid_argument("energy trajectory: segment duration must be finite and > 0 s, got " +
                                std::to_string(b.duration_s));
  }
}

}  // namespace

void JointLimits::validate() const {
  if (!std::isfinite(lower_rad) || !std::isfinite(upper_rad) || !(lower_rad < upper_rad)) {
    throw std::invalid_argument("energy trajectory: joint limits need finite lower < upper");
  }
  if (!std::isfinite(speed_rad_s) || !(speed_rad_s > 0.0)) {
    throw std::invalid_argument("energy trajectory: the speed limit must be finite and > 0 rad/s");
  }
  if (!std::isfinite(penalty_J_s) || !(penalty_J_s > 0.0)) {
    throw std::invalid_argument("energy trajectory: the limits' penalty must be finite and > 0 J s");
  }
}

LimitExcess limit_excess(const ArmCubicSegment& segment, const JointLimits& limits) {
  LimitExcess out;
  for (const CubicSegment* joint : {&segment.theta, &segment.phi}) {
    const CubicSegment::Extremes e = joint->extremes();
    out.angle_rad += std::max(0.0, limits.lower_rad - e.min_angle_rad) + std::max(0.0, e.max_angle_rad - limits.upper_rad);
    out.speed_rad_s += std::max(0.0, e.max_speed_rad_s - limits.speed_rad_s);
  }
  return out;
}

ArmCubicSegment SegmentBoundary::segment(double a3_rad_s3, double b3_rad_s3) const {
  return {CubicSegment::from_boundary(start.theta_rad, start_theta_velocity_rad_s, end.theta_rad,
                                      duration_s, a3_rad_s3),
          CubicSegment::from_boundary(start.phi_rad, start_phi_velocity_rad_s, end.phi_rad,
                                      duration_s, b3_rad_s3)};
}

SegmentEnergyObjective::SegmentEnergyObjective(const TwoLinkArmGeometry& arm, EnergyModel model,
                                               const SegmentBoundary& boundary,
                                               const numerics::AdaptiveSimpsonOptions& quadrature,
                                               const JointLimits& limits)
    : arm_(arm),
      model_(model),
      boundary_(boundary),
      quadrature_(quadrature),
      limits_(limits),
      counters_(std::make_shared<Counters>()) {
  arm_.validate();
  quadrature_.validate();
  validate_boundary(boundary_);
  if (limits_.enforce) limits_.validate();
}

double SegmentEnergyObjective::energy_J(double a3_rad_s3, double b3_rad_s3, double t_s) const {
  const ArmMotion m = motion_at(boundary_.segment(a3_rad_s3, b3_rad_s3), t_s);
  return mechanical_energy_J(arm_, model_, m.theta.angle_rad, m.phi.angle_rad,
                             m.theta.velocity_rad_s, m.phi.velocity_rad_s);
}

numerics::QuadratureResult SegmentEnergyObjective::integrate(double a3_rad_s3,
                                                             double b3_rad_s3) const {
  // The coefficients once (eq. (4)), then E(t) of eq. (5)/(6) along eq. (2).
  const ArmCubicSegment seg = boundary_.segment(a3_rad_s3, b3_rad_s3);
  const auto integrand = [this, &seg](double t_s) {
    const ArmMotion m = motion_at(seg, t_s);
    return mechanical_energy_J(arm_, model_, m.theta.angle_rad, m.phi.angle_rad,
                               m.theta.velocity_rad_s, m.phi.velocity_rad_s);
  };
  numerics::QuadratureResult r =
      numerics::adaptive_simpson(integrand, 0.0, boundary_.duration_s, quadrature_);
  counters_->integrand_evaluations += r.evaluations;
  counters_->integrals += 1;
  return r;
}

numerics::Objective SegmentEnergyObjective::as_objective() const {
  const SegmentEnergyObjective self = *this;  // shares the counters
  return [self](const Eigen::VectorXd& x) {
    if (x.size() != 2) {
      throw std::invalid_argument("energy trajectory: the objective takes (a3, b3), got " +
                                  std::to_string(x.size()) + " values");
    }
    const double energy = self.integrate(x(0), x(1)).value;
    if (!self.limits_.enforce) return energy;
    const LimitExcess e = self.excess(x(0), x(1));
    return energy + self.limits_.penalty_J_s * (e.angle_rad + e.speed_rad_s);
  };
}

numerics::SearchBounds segment_search_bounds(const SegmentBoundary& boundary,
                                             const SearchBoxOptions& options) {
  validate_boundary(boundary);
  if (!std::isfinite(options.search_half_width_factor) || !(options.search_half_width_factor > 0.0) ||
      !std::isfinite(options.min_search_scale_rad) || !(options.min_search_scale_rad > 0.0)) {
    throw std::invalid_argument(
        "energy trajectory: search_half_width_factor and min_search_scale_rad must be finite and > 0");
  }
  const double t = boundary.duration_s;
  const double theta_scale = std::abs(boundary.end.theta_rad - boundary.start.theta_rad) +
                             std::abs(boundary.start_theta_velocity_rad_s) * t;
  const double phi_scale = std::abs(boundary.end.phi_rad - boundary.start.phi_rad) +
                           std::abs(boundary.start_phi_velocity_rad_s) * t;
  const double scale = std::max({theta_scale, phi_scale, options.min_search_scale_rad});
  const double w = options.search_half_width_factor * scale / (t * t * t);
  numerics::SearchBounds box;
  box.lower = Eigen::Vector2d(-w, -w);
  box.upper = Eigen::Vector2d(w, w);
  return box;
}

double PlannedTrajectory::duration_s() const {
  double total = 0.0;
  for (const PlannedSegment& s : segments) total += s.boundary.duration_s;
  return total;
}

ArmMotion PlannedTrajectory::motion_at(double t_s) const {
  if (segments.empty()) return {};
  double start = 0.0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double end = start + segments[k].boundary.duration_s;
    if (t_s < end || k + 1 == segments.size()) {
      const double local = std::clamp(t_s - start, 0.0, segments[k].boundary.duration_s);
      return bhattacharyya::motion_at(segments[k].segment, local);
    }
    start = end;
  }
  return {};
}

PlannedSegment plan_segment(const TwoLinkArmGeometry& arm, const SegmentBoundary& boundary, const PlannerOptions& options,
                            const SegmentOptimizer& optimizer) {
  if (!optimizer) throw std::invalid_argument("energy trajectory: no optimiser given");
  PlannedSegment out;
  out.boundary = boundary;
  const SegmentEnergyObjective objective(arm, options.energy_model, out.boundary,
                                         options.quadrature, options.limits);
  out.search_bounds = segment_search_bounds(out.boundary, options.search_box);
  out.optimization = optimizer(objective.as_objective(), out.search_bounds);
  const Eigen::VectorXd& best = out.optimization.best_point;
  if (best.size() != 2 || !best.allFinite()) {
    throw std::invalid_argument("energy trajectory: the optimiser returned a best point with " +
                                std::to_string(best.size()) +
                                " values or a non-finite one (need finite (a3, b3))");
  }
  const Eigen::VectorXd x = out.search_bounds.clamp(best);
  out.a3_rad_s3 = x(0);
  out.b3_rad_s3 = x(1);
  out.segment = out.boundary.segment(out.a3_rad_s3, out.b3_rad_s3);
  // F_K recomputed here rather than trusting best_value, so the reported energy is the one of
  // the returned segment whatever the optimiser's bookkeeping.
  const numerics::QuadratureResult q = objective.integrate(out.a3_rad_s3, out.b3_rad_s3);
  out.energy_integral_J_s = q.value;
  out.quadrature_tolerance_met = q.tolerance_met;
  out.limit_excess = limit_excess(out.segment, options.limits);
  out.integrand_evaluations = objective.integrand_evaluations();
  return out;
}

PlannedTrajectory plan_energy_trajectory(const TwoLinkArmGeometry& arm,
                                         const std::vector<ArmPose>& via_points,
                                         const PlannerOptions& options,
                                         const SegmentOptimizer& optimizer) {
  if (via_points.size() < 2) {
    throw std::invalid_argument(
        "energy trajectory: need at least 2 via-points (a start and a target), got " +
        std::to_string(via_points.size()));
  }
  for (std::size_t k = 0; k < via_points.size(); ++k) {
    if (!finite_pose(via_points[k])) {
      throw std::invalid_argument("energy trajectory: via-point " + std::to_string(k) +
                                  " is not finite");
    }
  }
  if (!optimizer) throw std::invalid_argument("energy trajectory: no optimiser given");
  arm.validate();

  PlannedTrajectory plan;
  double theta_velocity = 0.0;  // "At the initial point angular velocities are zero"
  double phi_velocity = 0.0;
  for (std::size_t k = 0; k + 1 < via_points.size(); ++k) {
    const PlannedSegment out = plan_segment(arm, {via_points[k], theta_velocity, phi_velocity, via_points[k + 1], options.segment_duration_s},
                                            options, optimizer);
    // Continuity of angular velocity at the via-point (Section 2.1).
    theta_velocity = out.segment.theta.end_velocity_rad_s();
    phi_velocity = out.segment.phi.end_velocity_rad_s();
    plan.total_energy_integral_J_s += out.energy_integral_J_s;
    plan.total_objective_evaluations += out.optimization.evaluations;
    plan.total_integrand_evaluations += out.integrand_evaluations;
    plan.segments_beyond_limits += out.limit_excess.within() ? 0 : 1;
    plan.segments.push_back(out);
  }
  return plan;
}

PlannedTrajectory rest_to_rest_trajectory(const TwoLinkArmGeometry& arm,
                                          const std::vector<ArmPose>& via_points,
                                          const PlannerOptions& options) {
  if (via_points.size() < 2) {
    throw std::invalid_argument(
        "energy trajectory: need at least 2 via-points (a start and a target), got " +
        std::to_string(via_points.size()));
  }
  for (std::size_t k = 0; k < via_points.size(); ++k) {
    if (!finite_pose(via_points[k])) {
      throw std::invalid_argument("energy trajectory: via-point " + std::to_string(k) + " is not finite");
    }
  }
  arm.validate();
  PlannedTrajectory plan;
  const double t = options.segment_duration_s;
  for (std::size_t k = 0; k + 1 < via_points.size(); ++k) {
    PlannedSegment out;
    out.boundary = {via_points[k], 0.0, 0.0, via_points[k + 1], t};
    const SegmentEnergyObjective objective(arm, options.energy_model, out.boundary, options.quadrature);
    out.a3_rad_s3 = -2.0 * (via_points[k + 1].theta_rad - via_points[k].theta_rad) / (t * t * t);
    out.b3_rad_s3 = -2.0 * (via_points[k + 1].phi_rad - via_points[k].phi_rad) / (t * t * t);
    out.segment = out.boundary.segment(out.a3_rad_s3, out.b3_rad_s3);
    const numerics::QuadratureResult q = objective.integrate(out.a3_rad_s3, out.b3_rad_s3);
    out.energy_integral_J_s = q.value;
    out.quadrature_tolerance_met = q.tolerance_met;
    out.limit_excess = limit_excess(out.segment, options.limits);
    out.integrand_evaluations = objective.integrand_evaluations();
    plan.total_energy_integral_J_s += out.energy_integral_J_s;
    plan.total_integrand_evaluations += out.integrand_evaluations;
    plan.segments_beyond_limits += out.limit_excess.within() ? 0 : 1;
    plan.segments.push_back(out);
  }
  return plan;
}

}  // namespace bcisim::control::bhattacharyya
