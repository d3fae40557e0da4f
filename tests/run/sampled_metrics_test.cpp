#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/run/rakshit2020/sampled_metrics.hpp"

using bcisim::run::first_crossing_time;
using bcisim::run::settling_time;

TEST(SampledMetrics, FirstCrossingIsInterpolated) {
  const std::vector<double> t{0, 1, 2, 3};
  const std::vector<double> y{0, 2, 4, 6};
  EXPECT_DOUBLE_EQ(*first_crossing_time(t, y, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(*first_crossing_time(t, y, 4.0), 2.0);  // exactly on a sample
  EXPECT_FALSE(first_crossing_time(t, y, 7.0).has_value());
  EXPECT_DOUBLE_EQ(*first_crossing_time(t, y, 5.0, 2), 2.5);
}

TEST(SampledMetrics, SettlingTimeOfADampedOscillation) {
  // y = 1 - e^{-t} cos(5t): the last exit from the 2 % band is where e^{-t}|cos 5t| = 0.02.
  std::vector<double> t, y;
  for (int k = 0; k <= 100000; ++k) {
    const double tk = k * 1e-4;
    t.push_back(tk);
    y.push_back(1.0 - std::exp(-tk) * std::cos(5.0 * tk));
  }
  const auto ts = settling_time(t, y, 1.0, 0.02, 0.0);
  ASSERT_TRUE(ts.has_value());
  // Reference: scan the analytic envelope condition on a much finer grid.
  double last_outside = 0;
  for (int k = 0; k <= 10000000; ++k) {
    const double tk = k * 1e-6;
    if (std::exp(-tk) * std::fabs(std::cos(5.0 * tk)) > 0.02) last_outside = tk;
  }
  EXPECT_NEAR(*ts, last_outside, 1e-5);
}

TEST(SampledMetrics, SettlingTimeEdgeCases) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(*settling_time(t, std::vector<double>{1, 1, 1, 1, 1}, 1.0, 0.02, 0.0), 0.0);
  EXPECT_FALSE(settling_time(t, std::vector<double>{1, 1, 1, 1, 2}, 1.0, 0.02, 0.0).has_value());
  // Outside before t_start does not count; measured from t_start.
  EXPECT_DOUBLE_EQ(*settling_time(t, std::vector<double>{5, 1, 1, 1, 1}, 1.0, 0.02, 1.0), 0.0);
  // Exit between t = 2 (y = 2) and t = 3 (y = 1): band edge 1.02 at t = 2.98; from t_start 1.
  EXPECT_NEAR(*settling_time(t, std::vector<double>{0, 0, 2, 1, 1}, 1.0, 0.02, 1.0), 1.98, 1e-12);
}
