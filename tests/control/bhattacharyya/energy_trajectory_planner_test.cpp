// Paper 3's objective and planner (models/control/bhattacharyya/energy_trajectory_planner.hpp):
// F_K(a3, b3) of eq. (7) by adaptive Simpson against a brute-force fine composite Simpson rule,
// the search box, and the planner's chaining (rest at the start, velocity continuity at every
// via-point, the totals) with a simple deterministic optimiser written here for the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/control/bhattacharyya/energy_trajectory_planner.hpp"
#include "tests/control/bhattacharyya/test_minimiser.hpp"

namespace bcisim::control::bhattacharyya {
namespace {

SegmentBoundary example_boundary() {
  SegmentBoundary b;
  b.start = ArmPose::from_deg(20.0, 25.0);
  b.start_theta_velocity_rad_s = 0.4;
  b.start_phi_velocity_rad_s = -0.3;
  b.end = ArmPose::from_deg(30.0, 35.0);
  b.duration_s = 0.5;
  return b;
}

// Composite Simpson with n (even) panels of E(t), computed from the cubic and the energy function
// directly, not through the objective.
double composite_simpson(const TwoLinkArmGeometry& arm, EnergyModel model,
                         const SegmentBoundary& b, double a3, double b3, int n) {
  const ArmCubicSegment seg = b.segment(a3, b3);
  const auto e = [&](double t) {
    const ArmMotion m = motion_at(seg, t);
    return mechanical_energy_J(arm, model, m.theta.angle_rad, m.phi.angle_rad,
                               m.theta.velocity_rad_s, m.phi.velocity_rad_s);
  };
  const double h = b.duration_s / n;
  double sum = e(0.0) + e(b.duration_s);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * e(i * h);
  return sum * h / 3.0;
}

TEST(SegmentEnergyObjective, MatchesFineCompositeSimpson) {
  const TwoLinkArmGeometry arm;
  const SegmentBoundary b = example_boundary();
  for (const EnergyModel model : {EnergyModel::kDerived, EnergyModel::kPrinted}) {
    const SegmentEnergyObjective f(arm, model, b);
    for (const auto& ab : std::vector<std::pair<double, double>>{
             {0.0, 0.0}, {12.0, -18.0}, {-30.0, 25.0}, {60.0, 60.0}}) {
      const numerics::QuadratureResult q = f.integrate(ab.first, ab.second);
      const double brute = composite_simpson(arm, model, b, ab.first, ab.second, 20000);
      EXPECT_TRUE(q.tolerance_met);
      EXPECT_NEAR(q.value, brute, 1e-11 * brute) << to_string(model) << " " << ab.first;
      // The objective's vector form is the same number.
      EXPECT_EQ(f.as_objective()(Eigen::Vector2d(ab.first, ab.second)), q.value);
    }
  }
}

TEST(SegmentEnergyObjective, HeightAddsAConstantAndCountsAreShared) {
  TwoLinkArmGeometry arm;
  const SegmentBoundary b = example_boundary();
  const SegmentEnergyObjective low(arm, EnergyModel::kDerived, b);
  arm.base_height_m += 1.0;
  const SegmentEnergyObjective high(arm, EnergyModel::kDerived, b);
  // g H (m1 + m2) T: the same shift for every (a3, b3), so the optimum does not move.
  const double shift = arm.gravity_m_s2 * (arm.upper_mass_kg + arm.fore_mass_kg) * b.duration_s;
  EXPECT_NEAR(high.energy_integral_J_s(5.0, -7.0) - low.energy_integral_J_s(5.0, -7.0), shift, 1e-9);
  const numerics::Objective obj = low.as_objective();
  const std::int64_t before = low.integrals();
  obj(Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(low.integrals(), before + 1);
  EXPECT_GT(low.integrand_evaluations(), 0);
  EXPECT_THROW(obj(Eigen::Vector3d(1.0, 2.0, 3.0)), std::invalid_argument);
}

TEST(SegmentSearchBounds, ScaleWithTheLargerMoveAndStayOpen) {
  SegmentBoundary b = example_boundary();  // 10 deg each, start velocities 0.4 and -0.3 rad/s
  const double t3 = b.duration_s * b.duration_s * b.duration_s;
  const double s_theta = 10.0 * kPi / 180.0 + 0.4 * b.duration_s;
  const numerics::SearchBounds box = segment_search_bounds(b);
  EXPECT_NEAR(box.upper(0), 20.0 * s_theta / t3, 1e-12);
  EXPECT_NEAR(box.lower(0), -20.0 * s_theta / t3, 1e-12);
  EXPECT_EQ(box.upper(1), box.upper(0));  // one scale for both joints
  // A joint that does not move gets the other's scale ...
  b.end.theta_rad = b.start.theta_rad;
  b.start_theta_velocity_rad_s = 0.0;
  const double s_phi = 10.0 * kPi / 180.0 + 0.3 * b.duration_s;
  EXPECT_NEAR(segment_search_bounds(b).upper(0), 20.0 * s_phi / t3, 1e-12);
  // ... and when nothing moves the s_min box keeps it open.
  b.end = b.start;
  b.start_phi_velocity_rad_s = 0.0;
  const numerics::SearchBounds still = segment_search_bounds(b);
  EXPECT_NEAR(still.upper(1), 20.0 * (kPi / 180.0) / t3, 1e-12);
  EXPECT_NO_THROW(still.validate());
  SearchBoxOptions bad;
  bad.search_half_width_factor = 0.0;
  EXPECT_THROW(segment_search_bounds(b, bad), std::invalid_argument);
}

// The test-only minimiser (grid, golden-section sweeps, Newton polish).
numerics::OptimizationResult grid_golden_newton_2d(const numerics::Objective& f,
                                               const numerics::SearchBounds& box) {
  return test_support::grid_golden_newton(f, box);
}

TEST(EnergyTrajectoryPlanner, ChainsSegmentsWithContinuousVelocity) {
  const TwoLinkArmGeometry arm;
  // Paper 3's Fig. 5 path from (20, 25) deg towards (90, 60) deg in steps of 10 deg.
  std::vector<ArmPose> via;
  for (const auto& p : std::vector<std::pair<double, double>>{
           {20, 25}, {20, 35}, {20, 45}, {20, 55}, {20, 60}, {30, 60}, {40, 60}, {50, 60},
           {60, 60}, {70, 60}, {80, 60}, {90, 60}}) {
    via.push_back(ArmPose::from_deg(p.first, p.second));
  }
  // The printed energy only on the first 4 segments: along the whole path its greedy plan runs
  // away (see PrintedEnergyChainRunsAway).
  const std::vector<ArmPose> via_printed(via.begin(), via.begin() + 5);
  for (const EnergyModel model : {EnergyModel::kDerived, EnergyModel::kPrinted}) {
    PlannerOptions o;
    o.energy_model = model;
    const std::vector<ArmPose>& path = model == EnergyModel::kDerived ? via : via_printed;
    const PlannedTrajectory plan = plan_energy_trajectory(arm, path, o, grid_golden_newton_2d);
    ASSERT_EQ(plan.segments.size(), path.size() - 1);
    double total = 0.0;
    std::int64_t evaluations = 0, integrand = 0;
    for (std::size_t k = 0; k < plan.segments.size(); ++k) {
      const PlannedSegment& s = plan.segments[k];
      const ArmMotion start = motion_at(s.segment, 0.0);
      const ArmMotion end = motion_at(s.segment, o.segment_duration_s);
      EXPECT_DOUBLE_EQ(start.theta.angle_rad, via[k].theta_rad);
      EXPECT_DOUBLE_EQ(start.phi.angle_rad, via[k].phi_rad);
      // Rounding of eq. (4) with coefficients of up to ~100 rad/s^3.
      EXPECT_NEAR(end.theta.angle_rad, via[k + 1].theta_rad, 1e-10);
      EXPECT_NEAR(end.phi.angle_rad, via[k + 1].phi_rad, 1e-10);
      if (k == 0) {
        EXPECT_EQ(start.theta.velocity_rad_s, 0.0);
        EXPECT_EQ(start.phi.velocity_rad_s, 0.0);
      } else {
        const ArmMotion prev_end = motion_at(plan.segments[k - 1].segment, o.segment_duration_s);
        EXPECT_EQ(start.theta.velocity_rad_s, prev_end.theta.velocity_rad_s);
        EXPECT_EQ(start.phi.velocity_rad_s, prev_end.phi.velocity_rad_s);
      }
      // The reported energy is F_K of the returned segment, and the optimiser found at least the
      // grid's best.
      const SegmentEnergyObjective f(arm, model, s.boundary);
      EXPECT_EQ(s.energy_integral_J_s, f.energy_integral_J_s(s.a3_rad_s3, s.b3_rad_s3));
      EXPECT_LE(s.energy_integral_J_s, f.energy_integral_J_s(0.0, 0.0) + 1e-12);
      EXPECT_TRUE(s.quadrature_tolerance_met);
      total += s.energy_integral_J_s;
      evaluations += s.optimization.evaluations;
      integrand += s.integrand_evaluations;
    }
    EXPECT_DOUBLE_EQ(plan.total_energy_integral_J_s, total);
    EXPECT_EQ(plan.total_objective_evaluations, evaluations);
    EXPECT_EQ(plan.total_integrand_evaluations, integrand);
    EXPECT_DOUBLE_EQ(plan.duration_s(), static_cast<double>(path.size() - 1) * o.segment_duration_s);
    const ArmMotion last = plan.motion_at(plan.duration_s());
    EXPECT_NEAR(last.theta.angle_rad, path.back().theta_rad, 1e-10);
    EXPECT_NEAR(last.phi.angle_rad, path.back().phi_rad, 1e-10);
    // Print the plan: the figures quoted in the report.
    std::printf("%s: total F = %.6f J s, %lld objective evaluations\n", to_string(model),
                plan.total_energy_integral_J_s,
                static_cast<long long>(plan.total_objective_evaluations));
    for (const PlannedSegment& s : plan.segments) {
      std::printf("  a3 %10.4f b3 %10.4f F %.6f  end vel %8.4f %8.4f rad/s  box |a3|<=%.2f |b3|<=%.2f\n",
                  s.a3_rad_s3, s.b3_rad_s3, s.energy_integral_J_s,
                  s.segment.theta.end_velocity_rad_s(), s.segment.phi.end_velocity_rad_s(),
                  s.search_bounds.upper(0), s.search_bounds.upper(1));
    }
  }
}

// The joint limits (not in the paper): unconstrained, the energy optimum of Fig. 5's path moves
// a joint far beyond the arm's 45 deg/s; with the exact penalty every segment keeps the limits,
// at an F_K at least the unconstrained one (a constrained minimum cannot be lower).
TEST(EnergyTrajectoryPlanner, EnforcedLimitsKeepEverySegmentInsideThem) {
  const TwoLinkArmGeometry arm;
  std::vector<ArmPose> via;
  for (const auto& p : std::vector<std::pair<double, double>>{{20, 25}, {20, 35}, {20, 45}, {20, 55}, {20, 60}, {30, 60}, {40, 60}}) {
    via.push_back(ArmPose::from_deg(p.first, p.second));
  }
  PlannerOptions free_options;
  const PlannedTrajectory free_plan = plan_energy_trajectory(arm, via, free_options, grid_golden_newton_2d);
  PlannerOptions limited = free_options;
  limited.limits.enforce = true;
  const PlannedTrajectory limited_plan = plan_energy_trajectory(arm, via, limited, grid_golden_newton_2d);
  EXPECT_GT(free_plan.segments_beyond_limits, 0);
  double free_peak = 0.0, limited_peak = 0.0;
  for (const PlannedSegment& s : free_plan.segments) {
    free_peak = std::max({free_peak, s.segment.theta.extremes().max_speed_rad_s, s.segment.phi.extremes().max_speed_rad_s});
  }
  for (const PlannedSegment& s : limited_plan.segments) {
    EXPECT_TRUE(s.limit_excess.within()) << s.limit_excess.speed_rad_s << " rad/s beyond";
    limited_peak = std::max({limited_peak, s.segment.theta.extremes().max_speed_rad_s, s.segment.phi.extremes().max_speed_rad_s});
  }
  EXPECT_EQ(limited_plan.segments_beyond_limits, 0);
  EXPECT_GT(free_peak, 2.0 * limited.limits.speed_rad_s);
  EXPECT_LE(limited_peak, limited.limits.speed_rad_s + 1e-12);
  // The first segment starts at rest in both plans: its constrained F_K is not below the free one.
  EXPECT_GE(limited_plan.segments[0].energy_integral_J_s, free_plan.segments[0].energy_integral_J_s - 1e-9);
  std::printf("peak joint speed: free %.1f deg/s, limited %.1f deg/s; F %.4f vs %.4f J s\n", free_peak * 180 / kPi,
              limited_peak * 180 / kPi, free_plan.total_energy_integral_J_s, limited_plan.total_energy_integral_J_s);
  // The penalty: F_K plus penalty x excess, as documented.
  const SegmentBoundary b = free_plan.segments[0].boundary;
  const double a3 = free_plan.segments[0].a3_rad_s3, b3 = free_plan.segments[0].b3_rad_s3;
  const SegmentEnergyObjective f(arm, EnergyModel::kDerived, b, planner_quadrature_defaults(), limited.limits);
  const LimitExcess e = f.excess(a3, b3);
  ASSERT_FALSE(e.within());
  EXPECT_DOUBLE_EQ(f.as_objective()(Eigen::Vector2d(a3, b3)),
                   f.energy_integral_J_s(a3, b3) + limited.limits.penalty_J_s * (e.angle_rad + e.speed_rad_s));
  JointLimits bad = limited.limits;
  bad.speed_rad_s = 0.0;
  EXPECT_THROW(SegmentEnergyObjective(arm, EnergyModel::kDerived, b, planner_quadrature_defaults(), bad), std::invalid_argument);
  bad = limited.limits;
  bad.upper_rad = bad.lower_rad;
  EXPECT_THROW(SegmentEnergyObjective(arm, EnergyModel::kDerived, b, planner_quadrature_defaults(), bad), std::invalid_argument);
}

// The baseline: rest-to-rest cubics stop at every via-point, and each segment's F_K is eq. (7) at
// its coefficients; a planned segment from rest beats it (the planner minimises the same F_K).
TEST(EnergyTrajectoryPlanner, RestToRestBaselineStopsAtEveryViaPoint) {
  const TwoLinkArmGeometry arm;
  const std::vector<ArmPose> via{ArmPose::from_deg(20, 25), ArmPose::from_deg(20, 35), ArmPose::from_deg(30, 35)};
  const PlannerOptions o;
  const PlannedTrajectory base = rest_to_rest_trajectory(arm, via, o);
  ASSERT_EQ(base.segments.size(), 2u);
  EXPECT_EQ(base.total_objective_evaluations, 0);
  for (std::size_t k = 0; k < 2; ++k) {
    const PlannedSegment& s = base.segments[k];
    EXPECT_NEAR(s.segment.theta.end_velocity_rad_s(), 0.0, 1e-12);
    EXPECT_NEAR(s.segment.phi.end_velocity_rad_s(), 0.0, 1e-12);
    EXPECT_NEAR(s.segment.theta.at(o.segment_duration_s).angle_rad, via[k + 1].theta_rad, 1e-12);
    // Peak speed 1.5 x the mean: 30 deg/s for 10 deg in 0.5 s, inside the arm's 45 deg/s.
    EXPECT_TRUE(s.limit_excess.within());
    const SegmentEnergyObjective f(arm, o.energy_model, s.boundary);
    EXPECT_EQ(s.energy_integral_J_s, f.energy_integral_J_s(s.a3_rad_s3, s.b3_rad_s3));
  }
  const PlannedSegment planned = plan_segment(arm, base.segments[0].boundary, o, grid_golden_newton_2d);
  EXPECT_LT(planned.energy_integral_J_s, base.segments[0].energy_integral_J_s);
  EXPECT_THROW(rest_to_rest_trajectory(arm, {via[0]}, o), std::invalid_argument);
}

TEST(EnergyTrajectoryPlanner, PrintedEnergyIsIndefiniteAndItsChainRunsAway) {
  // Eq. (6) as printed has no phidot^2 term: its kinetic part A thetadot^2 + C cos(theta)
  // cos(phi) thetadot phidot is an indefinite quadratic form, negative for phidot of the
  // opposite sign and large enough; the derived kinetic energy is never negative.
  const TwoLinkArmGeometry arm;
  const EnergyTerms printed = mechanical_energy_terms(arm, EnergyModel::kPrinted, 0.3, 0.2, 1.0, -20.0);
  const EnergyTerms derived = mechanical_energy_terms(arm, EnergyModel::kDerived, 0.3, 0.2, 1.0, -20.0);
  EXPECT_LT(printed.kinetic_J, 0.0);
  EXPECT_GT(derived.kinetic_J, 0.0);
  // Planned greedily along paper 3's Fig. 5 path, the printed criterion leaves each segment
  // faster (free end velocity, a box that grows with the start velocity) until F_K itself goes
  // negative: by the 11th segment F_K is below zero and the joints spin at > 100 rad/s.
  std::vector<ArmPose> via;
  for (const auto& p : std::vector<std::pair<double, double>>{
           {20, 25}, {20, 35}, {20, 45}, {20, 55}, {20, 60}, {30, 60}, {40, 60}, {50, 60},
           {60, 60}, {70, 60}, {80, 60}, {90, 60}}) {
    via.push_back(ArmPose::from_deg(p.first, p.second));
  }
  PlannerOptions o;
  o.energy_model = EnergyModel::kPrinted;
  const PlannedTrajectory plan = plan_energy_trajectory(arm, via, o, grid_golden_newton_2d);
  EXPECT_LT(plan.segments.back().energy_integral_J_s, 0.0);
  EXPECT_GT(std::abs(plan.segments.back().segment.phi.end_velocity_rad_s()), 100.0);
}

TEST(EnergyTrajectoryPlanner, RefusesBadInput) {
  const TwoLinkArmGeometry arm;
  const PlannerOptions o;
  try {
    plan_energy_trajectory(arm, {ArmPose::from_deg(20, 25)}, o, grid_golden_newton_2d);
    FAIL() << "one via-point accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 via-points"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plan_energy_trajectory(arm, {}, o, grid_golden_newton_2d), std::invalid_argument);
  EXPECT_THROW(plan_energy_trajectory(arm, {ArmPose{0, 0}, ArmPose{NAN, 0}}, o, grid_golden_newton_2d),
               std::invalid_argument);
  const std::vector<ArmPose> two{ArmPose::from_deg(20, 25), ArmPose::from_deg(30, 30)};
  EXPECT_THROW(plan_energy_trajectory(arm, two, o, SegmentOptimizer{}), std::invalid_argument);
  const SegmentOptimizer wrong_size = [](const numerics::Objective&, const numerics::SearchBounds&) {
    numerics::OptimizationResult r;
    r.best_point = Eigen::VectorXd::Zero(3);
    return r;
  };
  EXPECT_THROW(plan_energy_trajectory(arm, two, o, wrong_size), std::invalid_argument);
  PlannerOptions bad = o;
  bad.segment_duration_s = 0.0;
  EXPECT_THROW(plan_energy_trajectory(arm, two, bad, grid_golden_newton_2d), std::invalid_argument);
  // An optimiser stepping outside the box is clamped back into it.
  const SegmentOptimizer outside = [](const numerics::Objective&, const numerics::SearchBounds& box) {
    numerics::OptimizationResult r;
    r.best_point = box.upper * 10.0;
    return r;
  };
  const PlannedTrajectory clamped = plan_energy_trajectory(arm, two, o, outside);
  EXPECT_EQ(clamped.segments[0].a3_rad_s3, clamped.segments[0].search_bounds.upper(0));
}

}  // namespace
}  // namespace bcisim::control::bhattacharyya
