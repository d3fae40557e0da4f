// DcMotor (eq. 18, Table I) against an analytic reference that does not use CVODE: the exact
// solution of the linear ODE under a held voltage, x(t) = exp(M t) x_aug(0) with the augmented
// matrix M = [[A, b V + d τ], [0, 0]] (Eigen MatrixFunctions).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "models/plant/dc_motor.hpp"

namespace bcisim::plant {
namespace {

// Communication time from an integer nanosecond count, as the run loop does (never accumulated).
double seconds_at(std::int64_t step, std::int64_t period_ns) {
  return static_cast<double>(step * period_ns) * 1e-9;
}
constexpr std::int64_t kOneMsNs = 1'000'000;

// Exact state after `t_s` seconds from x0 with constant voltage and load.
Eigen::Vector3d exact_state(const DcMotorParams& p, const Eigen::Vector3d& x0, double voltage_v,
                            double load_n_m, double t_s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = -p.armature_resistance / p.armature_inductance;
  m(0, 1) = -p.back_emf_constant / p.armature_inductance;
  m(1, 0) = p.torque_constant / p.rotor_inertia;
  m(1, 1) = -p.viscous_friction / p.rotor_inertia;
  m(2, 1) = 1.0;
  m(0, 3) = voltage_v / p.armature_inductance;
  m(1, 3) = -load_n_m / p.rotor_inertia;
  Eigen::Vector4d xa;
  xa << x0, 1.0;
  const Eigen::Matrix4d e = (m * t_s).exp();
  return (e * xa).head<3>();
}

bool close(double actual, double expected, double rel, double abs_floor) {
  return std::abs(actual - expected) <= rel * std::abs(expected) + abs_floor;
}

TEST(DcMotor, StepResponseMatchesAnalyticToOnePpm) {
  const DcMotorParams p;
  DcMotor motor(p);
  ASSERT_FALSE(motor.failed()) << motor.failure_reason();
  double worst_speed = 0.0;
  double worst_angle = 0.0;
  for (std::int64_t k = 1; k <= 3000; ++k) {
    const double t = seconds_at(k, kOneMsNs);
    const StepResult r = motor.advance_to(t, 1.0);
    ASSERT_TRUE(r.ok) << r.reason;
    ASSERT_EQ(motor.time_s(), t);
    const Eigen::Vector3d x = exact_state(p, Eigen::Vector3d::Zero(), 1.0, 0.0, t);
    const DcMotorState s = motor.state();
    // 1e-6 relative, with an absolute floor far below the signal (the speed is ~1e-4 rad/s and
    // the angle ~1e-8 rad after the first millisecond; the floors are 1e-6 of the final scale's
    // thousandth so they only matter for those first samples).
    EXPECT_TRUE(close(s.speed_rad_s, x[1], 1e-6, 1e-9)) << "t=" << t << " " << s.speed_rad_s
                                                          << " vs " << x[1];
    EXPECT_TRUE(close(s.angle_rad, x[2], 1e-6, 1e-10)) << "t=" << t << " " << s.angle_rad
                                                         << " vs " << x[2];
    if (std::abs(x[1]) > 1e-3) worst_speed = std::max(worst_speed, std::abs(s.speed_rad_s / x[1] - 1));
    if (std::abs(x[2]) > 1e-3) worst_angle = std::max(worst_angle, std::abs(s.angle_rad / x[2] - 1));
  }
  std::printf("worst relative error: speed %.3g, angle %.3g; CVODE steps %ld, rhs %ld\n",
              worst_speed, worst_angle, motor.stats().steps, motor.stats().rhs_evaluations);
  EXPECT_LT(worst_speed, 1e-6);
  EXPECT_LT(worst_angle, 1e-6);
}

TEST(DcMotor, SteadyStateSpeedPerVolt) {
  const DcMotorParams p;
  DcMotor motor(p);
  // Slowest mode: 1/τ ≈ 5 1/s; after 10 s the transient is below e^-50.
  for (std::int64_t k = 1; k <= 10000; ++k) ASSERT_TRUE(motor.advance_to(seconds_at(k, kOneMsNs), 1.0).ok);
  const double formula = p.torque_constant /
                         (p.torque_constant * p.back_emf_constant +
                          p.armature_resistance * p.viscous_friction);
  std::printf("steady-state speed per volt %.9f rad/s/V (formula %.9f)\n",
              motor.state().speed_rad_s, formula);
  EXPECT_NEAR(motor.state().speed_rad_s, 16.13, 0.01);
  EXPECT_NEAR(motor.state().speed_rad_s, formula, 1e-6 * formula);
  // Steady state current balances friction: i = B ω / K_T.
  EXPECT_NEAR(motor.state().current_a, p.viscous_friction * formula / p.torque_constant, 1e-9);
}

TEST(DcMotor, EnergyBalancesWithJumpsAndLoad) {
  const DcMotorParams p;
  DcMotor motor(p);
  const std::pair<double, double> profile[] = {{1.0, 0.0}, {-2.0, 0.002}, {0.5, -0.001}};
  std::int64_t k = 0;
  for (const auto& [v, tau] : profile) {
    for (int i = 0; i < 700; ++i) {
      ++k;
      ASSERT_TRUE(motor.advance_to(seconds_at(k, kOneMsNs), v, tau).ok);
    }
  }
  const EnergyLedger e = motor.energy();
  const double stored = e.magnetic_stored_j + e.kinetic_stored_j;
  std::printf("E_in %.9g J, stored %.9g J, R %.9g J, B %.9g J, load %.9g J, residual %.3g J\n",
              e.electrical_input_j, stored, e.resistive_loss_j, e.viscous_loss_j, e.load_work_j,
              e.balance_residual_j());
  ASSERT_GT(std::abs(e.electrical_input_j), 0.1);
  ASSERT_NE(e.load_work_j, 0.0);
  // 0.1 % of the gross energy throughput (E_in can be small when regeneration cancels input).
  const double throughput = std::abs(e.electrical_input_j) + e.resistive_loss_j;
  EXPECT_LT(std::abs(e.balance_residual_j()), 1e-3 * throughput);
  // In practice the quadratures are far better than that.
  EXPECT_LT(std::abs(e.balance_residual_j()), 1e-7 * throughput);
}

TEST(DcMotor, ReinitOnlyOnInputJumps) {
  DcMotor motor;
  std::int64_t k = 0;
  auto run = [&](int n, double v, double tau) {
    for (int i = 0; i < n; ++i) ASSERT_TRUE(motor.advance_to(seconds_at(++k, kOneMsNs), v, tau).ok);
  };
  run(50, 0.0, 0.0);   // same as the initial held input (0 V, 0 N·m): no jump
  EXPECT_EQ(motor.stats().reinitializations, 0);
  run(50, 1.0, 0.0);
  EXPECT_EQ(motor.stats().reinitializations, 1);
  run(50, 1.0, 0.0);
  EXPECT_EQ(motor.stats().reinitializations, 1);
  run(1, 1.0, 0.01);   // load jump
  EXPECT_EQ(motor.stats().reinitializations, 2);
  run(10, -2.0, 0.01);
  EXPECT_EQ(motor.stats().reinitializations, 3);
  EXPECT_GT(motor.stats().steps, 0);
  EXPECT_GE(motor.stats().rhs_evaluations, motor.stats().steps);
}

TEST(DcMotor, MaxStepsOneFailsWithReason) {
  SolverOptions o;
  o.max_internal_steps = 1;
  DcMotor motor(DcMotorParams{}, o);
  const StepResult r = motor.advance_to(1.0, 1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("t = "), std::string::npos) << r.reason;
  std::printf("reason: %s\n", r.reason.c_str());
  // Sticky: later calls fail with the same reason, and the state is the last good one.
  const StepResult again = motor.advance_to(2.0, 1.0);
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.reason, r.reason);
  EXPECT_EQ(motor.time_s(), 0.0);
  EXPECT_EQ(motor.state().speed_rad_s, 0.0);
}

TEST(DcMotor, InvalidParametersAreAFailureNotACrash) {
  DcMotorParams p;
  p.armature_inductance = -0.02;
  DcMotor motor(p);
  EXPECT_TRUE(motor.failed());
  const StepResult r = motor.advance_to(0.001, 1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("armature_inductance"), std::string::npos) << r.reason;

  DcMotorParams q;
  q.rotor_inertia = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(q.validate().has_value());
  EXPECT_FALSE(DcMotorParams{}.validate().has_value());
}

TEST(DcMotor, AbsurdlyStiffParametersFailOrSucceedButNeverCrash) {
  DcMotorParams p;
  p.armature_inductance = 1e-300;   // valid but absurd: electrical time constant ~1e-300 s
  SolverOptions o;
  o.max_internal_steps = 50;
  DcMotor motor(p, o);
  const StepResult r = motor.advance_to(0.001, 1.0);
  if (!r.ok) {
    EXPECT_FALSE(r.reason.empty());
  } else {
    EXPECT_TRUE(std::isfinite(motor.state().current_a));
  }
}

TEST(DcMotor, NonFiniteVoltageIsRejected) {
  DcMotor motor;
  ASSERT_TRUE(motor.advance_to(0.001, 1.0).ok);
  const DcMotorState before = motor.state();
  const StepResult r = motor.advance_to(0.002, std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
  EXPECT_EQ(motor.state().speed_rad_s, before.speed_rad_s);
  EXPECT_FALSE(motor.advance_to(0.003, 1.0).ok);
  DcMotor other;
  EXPECT_FALSE(other.advance_to(0.001, 0.0, std::numeric_limits<double>::infinity()).ok);
}

TEST(DcMotor, TimeMustNotGoBackwards) {
  DcMotor motor;
  ASSERT_TRUE(motor.advance_to(0.002, 1.0).ok);
  EXPECT_TRUE(motor.advance_to(0.002, 1.0).ok);   // zero-length step: no-op
  EXPECT_FALSE(motor.advance_to(0.001, 1.0).ok);
}

TEST(DcMotor, MovableAndKeepsState) {
  static_assert(!std::is_copy_constructible_v<DcMotor>);
  static_assert(std::is_nothrow_move_constructible_v<DcMotor>);
  DcMotor a;
  ASSERT_TRUE(a.advance_to(0.01, 1.0).ok);
  const double w = a.state().speed_rad_s;
  DcMotor b(std::move(a));
  EXPECT_EQ(b.state().speed_rad_s, w);
  ASSERT_TRUE(b.advance_to(0.02, 1.0).ok);   // CVODE user data survived the move
  DcMotor c;
  c = std::move(b);
  ASSERT_TRUE(c.advance_to(0.03, 1.0).ok);
  const Eigen::Vector3d x = exact_state(DcMotorParams{}, Eigen::Vector3d::Zero(), 1.0, 0.0, 0.03);
  EXPECT_TRUE(close(c.state().speed_rad_s, x[1], 1e-6, 1e-9));
}

TEST(DcMotor, InitialStateAndLoadMatchAnalytic) {
  const DcMotorParams p;
  const DcMotorState s0{0.1, 5.0, 1.0};
  DcMotor motor(p, SolverOptions{}, s0);
  for (std::int64_t k = 1; k <= 500; ++k) ASSERT_TRUE(motor.advance_to(seconds_at(k, kOneMsNs), 2.0, 0.003).ok);
  const Eigen::Vector3d x = exact_state(p, Eigen::Vector3d(0.1, 5.0, 1.0), 2.0, 0.003, 0.5);
  EXPECT_TRUE(close(motor.state().current_a, x[0], 1e-6, 1e-9));
  EXPECT_TRUE(close(motor.state().speed_rad_s, x[1], 1e-6, 1e-9));
  EXPECT_TRUE(close(motor.state().angle_rad, x[2], 1e-6, 1e-9));
  EXPECT_LT(std::abs(motor.energy().balance_residual_j()), 1e-6);
}

// First-order hold (advance_to_ramped): an input ramp given at 1 ms points is integrated as the
// continuous ramp (compared with a zero-order staircase 100x finer) without restarting CVODE.
TEST(DcMotor, RampedInputsAreContinuousAndNeedNoRestart) {
  DcMotor ramped;
  DcMotor fine;
  const auto voltage = [](double t) { return 2.0 * t + 0.5 * std::sin(7.0 * t); };
  const auto load = [](double t) { return 0.01 * t; };
  for (int k = 1; k <= 1000; ++k) {
    const double t = 1e-3 * k;
    ASSERT_TRUE(ramped.advance_to_ramped(t, voltage(t), load(t)).ok);
    for (int j = 1; j <= 100; ++j) {
      const double tj = 1e-3 * (k - 1) + 1e-5 * j;
      const double mid = tj - 0.5e-5;  // the staircase samples the ramp at each sub-step's middle
      ASSERT_TRUE(fine.advance_to(tj, voltage(mid), load(mid)).ok);
    }
  }
  EXPECT_EQ(ramped.stats().reinitializations, 0);
  EXPECT_GT(fine.stats().reinitializations, 1000);
  const double move = std::abs(fine.state().angle_rad);
  EXPECT_GT(move, 1.0);
  EXPECT_LT(std::abs(ramped.state().angle_rad - fine.state().angle_rad), 1e-6 * move);
  EXPECT_LT(std::abs(ramped.state().speed_rad_s - fine.state().speed_rad_s), 1e-6 * std::abs(fine.state().speed_rad_s));
  EXPECT_NEAR(ramped.energy().balance_residual_j(), 0.0, 1e-7 * ramped.energy().electrical_input_j);
}

// eq. (11)'s exponential handed to CVODE as the function it is (VoltageProfile): against the
// analytic solution of eq. (18) for V(t) = A exp(-lambda (t - t_ref)) (the linear system augmented
// with the voltage, v' = -lambda v, by the matrix exponential), over 3 s of 1 ms calls with one
// CVODE restart, the first call's; another profile is a jump (a second restart).
TEST(DcMotor, ExponentialVoltageProfileIsIntegratedAsTheFunctionWithoutRestarts) {
  const DcMotorParams p;
  const VoltageProfile profile{-4.0, 0.5, 0.2};
  DcMotor motor(p);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = -p.armature_resistance / p.armature_inductance;
  m(0, 1) = -p.back_emf_constant / p.armature_inductance;
  m(0, 3) = 1.0 / p.armature_inductance;
  m(1, 0) = p.torque_constant / p.rotor_inertia;
  m(1, 1) = -p.viscous_friction / p.rotor_inertia;
  m(2, 1) = 1.0;
  m(3, 3) = -profile.decay_per_s;
  Eigen::Vector4d x0(0.0, 0.0, 0.0, profile.at(0.0));
  for (std::int64_t k = 1; k <= 3000; ++k) {
    const double t = seconds_at(k, kOneMsNs);
    ASSERT_TRUE(motor.advance_to(t, 0.0, 0.0, profile).ok);
    if (k % 1000 != 0) continue;
    const Eigen::Vector4d exact = (m * t).exp() * x0;
    std::printf("t = %.0f s: speed %.9g vs %.9g rad/s, angle %.9g vs %.9g rad\n", t, motor.state().speed_rad_s, exact(1),
                motor.state().angle_rad, exact(2));
    EXPECT_TRUE(close(motor.state().speed_rad_s, exact(1), 1e-6, 1e-9)) << t;
    EXPECT_TRUE(close(motor.state().angle_rad, exact(2), 1e-6, 1e-9)) << t;
    EXPECT_TRUE(close(motor.state().current_a, exact(0), 1e-6, 1e-9)) << t;
  }
  EXPECT_EQ(motor.stats().reinitializations, 1);
  std::printf("CVODE steps over 3000 calls: %ld\n", motor.stats().steps);
  EXPECT_LT(motor.stats().steps, 4000);
  EXPECT_NEAR(motor.energy().balance_residual_j(), 0.0, 1e-7 * std::abs(motor.energy().electrical_input_j));
  const VoltageProfile reversed{4.0, 0.5, 0.2};
  ASSERT_TRUE(motor.advance_to(3.001, 0.0, 0.0, reversed).ok);
  EXPECT_EQ(motor.stats().reinitializations, 2);
  const VoltageProfile not_finite{1.0, std::numeric_limits<double>::quiet_NaN(), 0.0};
  EXPECT_FALSE(motor.advance_to(3.002, 0.0, 0.0, not_finite).ok);
}

}  // namespace
}  // namespace bcisim::plant
