// Stability margin on K of 1 + K G1 G2 = 0 (Section IV: "stable for 0 < K < 4.12", λ = 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "models/plant/paper_transfer_functions.hpp"
#include "models/plant/polynomial.hpp"
#include "models/plant/root_locus.hpp"
#include "models/plant/routh_hurwitz.hpp"

namespace bcisim::plant {
namespace {

// Independent exact crossing: on s = jω, D(jω) + K N(jω) = 0 splits into real and imaginary
// parts, Dr + K Nr = 0 and Di + K Ni = 0. Eliminating K: Dr Ni - Di Nr = 0, a real polynomial in
// ω; each positive real root ω gives K = -Dr/Nr. The margin is the smallest positive such K.
double exact_crossing_gain(const TransferFunction& ol, double* omega_out) {
  auto split = [](const Polynomial& p, Polynomial& re, Polynomial& im) {
    // p(jω) = Σ c_k j^k ω^k: j^k cycles 1, j, -1, -j.
    re = Polynomial::Zero(p.size());
    im = Polynomial::Zero(p.size());
    for (Eigen::Index k = 0; k < p.size(); ++k) {
      const double sign = (k % 4 == 0 || k % 4 == 1) ? 1.0 : -1.0;
      (k % 2 == 0 ? re : im)[k] = sign * p[k];
    }
    re = trim(re);
    im = trim(im);
  };
  Polynomial dr, di, nr, ni;
  split(ol.denominator(), dr, di);
  split(ol.numerator(), nr, ni);
  const Polynomial eq = add(multiply(dr, ni), scale(multiply(di, nr), -1.0));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : roots(eq)) {
    if (std::abs(w.imag()) > 1e-9 * std::max(1.0, std::abs(w.real())) || w.real() <= 0.0) continue;
    const double omega = w.real();
    const double k = -evaluate(dr, omega) / evaluate(nr, omega);
    if (k > 0.0 && k < best) {
      best = k;
      *omega_out = omega;
    }
  }
  return best;
}

StabilityMargin margin_for(const TransferFunction& ol) {
  const StabilityMargin m = stability_margin_gain(ol, 100.0, 1e-10);
  EXPECT_TRUE(m.ok) << m.error;
  EXPECT_TRUE(m.routh_stable_below);
  EXPECT_FALSE(m.routh_stable_above);
  return m;
}

TEST(StabilityMargin, ExactTableIAtLambdaHalf) {
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  const StabilityMargin m = margin_for(ol);
  double omega = 0.0;
  const double exact = exact_crossing_gain(ol, &omega);
  std::printf("margin (Table I exact, lambda 0.5, dT 1 s): K* = %.6f (exact crossing %.6f at "
              "omega %.6f rad/s, bisection %d iterations)\n",
              m.gain, exact, omega, m.bisection_iterations);
  EXPECT_NEAR(m.gain, 4.11, 0.01);   // paper: 4.12; REFERENCE.md: 4.11
  EXPECT_NEAR(m.gain, exact, 1e-6);
  EXPECT_NEAR(m.crossing_frequency_rad_s, omega, 1e-4);
}

TEST(StabilityMargin, RoundedEq20GivesFourPointSixteen) {
  const TransferFunction ol = series(p300_controller_transfer_function(1.0, 0.5, 1.0),
                                     rounded_eq20_motor_transfer_function());
  const StabilityMargin m = margin_for(ol);
  double omega = 0.0;
  const double exact = exact_crossing_gain(ol, &omega);
  std::printf("margin (eq. 20 as printed 0.0033/0.201): K* = %.6f (exact %.6f)\n", m.gain, exact);
  EXPECT_NEAR(m.gain, 4.16, 0.01);
  EXPECT_NEAR(m.gain, exact, 1e-6);
  // REFERENCE.md's 0.00333/0.2005 rounding does NOT give 4.16 (it is the faithful rounding of
  // Table I and lands on the exact value).
  const TransferFunction ref_rounding(make_polynomial({16.13}),
                                      make_polynomial({0.0, 1.0, 0.2005, 0.00333}));
  const StabilityMargin r = margin_for(series(p300_controller_transfer_function(1.0, 0.5, 1.0),
                                              ref_rounding));
  std::printf("margin (REFERENCE.md rounding 0.00333/0.2005): K* = %.6f\n", r.gain);
  EXPECT_NEAR(r.gain, 4.1127, 1e-3);
}

TEST(StabilityMargin, MovesLittleWithLambda) {
  const double expected[][2] = {{0.1, 4.108}, {1.0, 4.112}};
  for (const auto& [lambda, k_ref] : expected) {
    const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, lambda, 1.0);
    const StabilityMargin m = margin_for(ol);
    double omega = 0.0;
    const double exact = exact_crossing_gain(ol, &omega);
    std::printf("margin lambda %.1f: K* = %.6f (exact %.6f)\n", lambda, m.gain, exact);
    EXPECT_NEAR(m.gain, k_ref, 1e-3);
    EXPECT_NEAR(m.gain, exact, 1e-6);
  }
}

TEST(StabilityMargin, RouthAndEigenvaluesAgreeAlongTheLocus) {
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  for (double k : {0.1, 1.0, 2.0, 4.0, 4.2, 8.0, 50.0}) {
    EXPECT_EQ(closed_loop_stable(ol, k), routh_hurwitz_stable(closed_loop_characteristic(ol, k)))
        << "K = " << k;
  }
  EXPECT_TRUE(closed_loop_stable(ol, 4.0));
  EXPECT_FALSE(closed_loop_stable(ol, 4.2));
}

TEST(StabilityMargin, ReportsWhenNoMarginInRange) {
  // 1/(s+1): stable for every K > 0.
  const TransferFunction ol(make_polynomial({1}), make_polynomial({1, 1}));
  const StabilityMargin m = stability_margin_gain(ol, 100.0);
  EXPECT_FALSE(m.ok);
  EXPECT_FALSE(m.error.empty());
}

TEST(RootLocus, BranchesStartAtOpenLoopPolesAndAreContinuous) {
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  const auto gains = linear_gains(0.0, 10.0, 2001);
  ASSERT_EQ(gains.back(), 10.0);
  const auto locus = root_locus(ol, gains);
  ASSERT_EQ(locus.size(), gains.size());
  ASSERT_EQ(locus[0].poles.size(), 4u);
  // K = 0: the open-loop poles 0, -1 and the two motor poles.
  double sum = 0.0;
  for (const auto& p : locus[0].poles) sum += p.real();
  EXPECT_NEAR(sum, -1.0 - 7.46e-4 / 1.24e-5, 1e-8);
  for (std::size_t i = 1; i < locus.size(); ++i) {
    for (std::size_t b = 0; b < 4; ++b) {
      EXPECT_LT(std::abs(locus[i].poles[b] - locus[i - 1].poles[b]), 1.0)
          << "branch " << b << " jumps at K = " << locus[i].gain;
    }
  }
}

}  // namespace
}  // namespace bcisim::plant
