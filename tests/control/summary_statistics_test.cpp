// Student t quantile and the aggregates (mean, SD, 95 % CI).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "models/ml/student_t.hpp"
#include "models/control/summary_statistics.hpp"

namespace bcisim::control {
namespace {

using ml::student_t_cdf_integer_dof;
using ml::student_t_quantile;

TEST(StudentT, QuantilesOfTheTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262, 1e-3);
  EXPECT_NEAR(student_t_quantile(0.975, 100), 1.984, 1e-3);
  // Against mpmath (40 digits; scipy.stats.t.ppf is itself off by ~1e-11 here). 1 and 2 dof have
  // closed forms: tan(0.95 pi / 2) and 0.95 / sqrt(2 * 0.975 * 0.025).
  EXPECT_NEAR(student_t_quantile(0.975, 1), std::tan(0.95 * std::numbers::pi / 2.0), 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736174693314, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.3026527297494617894, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.1824463052837084359, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2621571627982049992, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 100), 1.9839715185235518946, 1e-13);
  EXPECT_NEAR(student_t_quantile(0.975, 1000), 1.9623390808264081039, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.9, 9), 1.3830287383966324587, 1e-13);
}

TEST(StudentT, CdfClosedFormsSymmetryAndInverse) {
  // 1 dof: Cauchy; 2 dof: 1/2 + t / (2 sqrt(2 + t^2)).
  EXPECT_NEAR(student_t_cdf_integer_dof(1.3, 1), 0.5 + std::atan(1.3) / std::numbers::pi, 1e-15);
  EXPECT_NEAR(student_t_cdf_integer_dof(1.3, 2), 0.5 + 1.3 / (2.0 * std::sqrt(2.0 + 1.69)), 1e-15);
  EXPECT_NEAR(student_t_cdf_integer_dof(1.3, 9), 0.88704681366347527107, 1e-14);  // mpmath
  EXPECT_NEAR(student_t_cdf_integer_dof(1.3, 100), 0.90170526828881687953, 1e-14);
  EXPECT_NEAR(student_t_cdf_integer_dof(-1.3, 9), 1.0 - 0.88704681366347527107, 1e-14);
  EXPECT_EQ(student_t_cdf_integer_dof(0.0, 5), 0.5);
  EXPECT_EQ(student_t_quantile(0.5, 5), 0.0);
  EXPECT_DOUBLE_EQ(student_t_quantile(0.025, 9), -student_t_quantile(0.975, 9));
  for (const int dof : {1, 2, 5, 30})
    for (const double p : {0.01, 0.3, 0.8, 0.999})
      EXPECT_NEAR(student_t_cdf_integer_dof(student_t_quantile(p, dof), dof), p, 1e-13) << dof << " " << p;
  EXPECT_THROW(student_t_quantile(0.975, 0), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.0, 3), std::invalid_argument);
}

TEST(Summary, MeanSdAndConfidenceInterval) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const auto s = summarize(x);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->n, 10u);
  EXPECT_DOUBLE_EQ(s->mean, 5.5);
  EXPECT_NEAR(s->sd, 3.0276503540974917, 1e-14);
  ASSERT_TRUE(s->ci95_half_width);
  EXPECT_NEAR(*s->ci95_half_width, 2.1658505896681691102, 1e-13);  // mpmath
}

TEST(Summary, EmptySingleAndNonFinite) {
  EXPECT_FALSE(summarize(std::vector<double>{}));
  const auto one = summarize(std::vector<double>{4.2});
  ASSERT_TRUE(one);
  EXPECT_EQ(one->n, 1u);
  EXPECT_EQ(one->mean, 4.2);
  EXPECT_EQ(one->sd, 0.0);
  EXPECT_FALSE(one->ci95_half_width);
  EXPECT_THROW(summarize(std::vector<double>{1.0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(summarize(std::vector<double>{1.0, INFINITY}), std::invalid_argument);
  // Constant values: sd 0, CI 0 (not NaN).
  const auto same = summarize(std::vector<double>{2.0, 2.0, 2.0});
  EXPECT_EQ(same->sd, 0.0);
  EXPECT_EQ(*same->ci95_half_width, 0.0);
}

TEST(Summary, MissingValuesAreCountedNotIgnored) {
  const std::vector<std::optional<double>> settling{24.0, std::nullopt, 22.0, std::nullopt, 26.0};
  const SummaryWithExclusions s = summarize_present(settling);
  EXPECT_EQ(s.excluded, 2u);
  ASSERT_TRUE(s.summary);
  EXPECT_EQ(s.summary->n, 3u);
  EXPECT_DOUBLE_EQ(s.summary->mean, 24.0);
  EXPECT_DOUBLE_EQ(s.summary->sd, 2.0);
  EXPECT_NEAR(*s.summary->ci95_half_width, 4.96827542350065976, 1e-13);  // t(0.975, 2) 2 / sqrt 3
  const std::vector<std::optional<double>> none{std::nullopt, std::nullopt};
  const SummaryWithExclusions n = summarize_present(none);
  EXPECT_EQ(n.excluded, 2u);
  EXPECT_FALSE(n.summary);
}

}  // namespace
}  // namespace bcisim::control
