// Exact step response (matrix-exponential ZOH) and step metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "models/plant/paper_transfer_functions.hpp"
#include "models/plant/step_response.hpp"

namespace bcisim::plant {
namespace {

TEST(StepResponse, FirstOrderAndProperMatchClosedForm) {
  const TransferFunction g(make_polynomial({1}), make_polynomial({1, 1}));   // 1/(s+1)
  const StepResponse r = step_response(g, 5.0, 0.01);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.time_s.size(), 501u);
  for (std::size_t k = 0; k < r.time_s.size(); ++k)
    EXPECT_NEAR(r.output[k], 1.0 - std::exp(-r.time_s[k]), 1e-13);
  // (s + 2)/(s + 1) = 1 + 1/(s+1): y = 2 - e^{-t}, with the direct feed-through at t = 0.
  const TransferFunction h(make_polynomial({2, 1}), make_polynomial({1, 1}));
  const StepResponse q = step_response(h, 2.0, 0.1);
  ASSERT_TRUE(q.ok);
  for (std::size_t k = 0; k < q.time_s.size(); ++k)
    EXPECT_NEAR(q.output[k], 2.0 - std::exp(-q.time_s[k]), 1e-13);
  EXPECT_FALSE(step_response(TransferFunction(make_polynomial({0, 0, 1}), make_polynomial({1, 1})),
                             1.0, 0.1).ok);   // improper
}

TEST(StepMetrics, SecondOrderZetaHalf) {
  // ωn = 1, ζ = 0.5: M_p = exp(-π ζ/√(1-ζ²)) = 16.303 %, t_p = π/ω_d = 3.6276 s,
  // 2 % settling (exact last exit from the band) 8.0763 s, rise 10-90 % 1.6376 s.
  const TransferFunction g(make_polynomial({1}), make_polynomial({1, 1, 1}));
  const StepMetrics m = step_metrics(g, 30.0, 0.001);
  ASSERT_TRUE(m.stable);
  EXPECT_DOUBLE_EQ(m.final_value, 1.0);
  EXPECT_NEAR(m.peak_overshoot_pct, 16.303, 0.01);
  EXPECT_NEAR(m.peak_time_s, 3.6276, 0.002);
  EXPECT_NEAR(m.settling_time_2pct_s, 8.0763, 0.002);
  EXPECT_NEAR(m.settling_time_2pct_s, 8.1, 0.05);
  EXPECT_NEAR(m.rise_time_10_90_s, 1.6376, 0.002);
  EXPECT_TRUE(m.settled);
  EXPECT_LT(m.steady_state_error, 1e-6);
}

TEST(StepMetrics, UnstableIsFlaggedWithoutNaN) {
  const TransferFunction g(make_polynomial({1}), make_polynomial({-1, 1}));   // pole at +1
  const StepMetrics m = step_metrics(g, 10.0, 0.01);
  EXPECT_FALSE(m.stable);
  EXPECT_FALSE(std::isnan(m.peak_overshoot_pct));
  EXPECT_FALSE(std::isnan(m.settling_time_2pct_s));
  EXPECT_EQ(m.peak_overshoot_pct, 0.0);
  // The paper's loop at K = 5 > K* = 4.11 is unstable.
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  EXPECT_FALSE(step_metrics(feedback(5.0 * ol), 30.0, 0.001).stable);
}

TEST(StepMetrics, NotSettledWithinWindow) {
  const TransferFunction g(make_polynomial({1}), make_polynomial({1, 1, 1}));
  const StepMetrics m = step_metrics(g, 5.0, 0.001);
  ASSERT_TRUE(m.stable);
  EXPECT_FALSE(m.settled);
  EXPECT_EQ(m.settling_time_2pct_s, 5.0);
}

TEST(StepMetrics, PaperLoopIsTypeOne) {
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  for (double k : {1.0, 4.0}) {
    const TransferFunction cl = feedback(k * ol);
    // K = 4 is close to K* = 4.11: lightly damped, settles after ~58 s, so a 150 s window.
    const StepMetrics m = step_metrics(cl, 150.0, 0.001);
    ASSERT_TRUE(m.stable) << "K = " << k;
    EXPECT_DOUBLE_EQ(m.final_value, 1.0);   // G2's pole at the origin
    std::printf("K = %.1f lambda 0.5: Mp %.4f %%, ts(2%%) %.4f s, tr(10-90) %.4f s, tp %.4f s, "
                "ess %.3g (%.3g %%), settled %d\n",
                k, m.peak_overshoot_pct, m.settling_time_2pct_s, m.rise_time_10_90_s,
                m.peak_time_s, m.steady_state_error, m.steady_state_error_pct, m.settled);
    EXPECT_TRUE(m.settled);
    EXPECT_LT(m.steady_state_error, 1e-3);
  }
}

}  // namespace
}  // namespace bcisim::plant
