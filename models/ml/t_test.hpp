#pragma once
// One-sample t-test (paper 1, Section V.F, Tables VI-VII): t = (mean - mu) / (s / sqrt(n)) with
// the sample standard deviation s (n - 1 denominator), n - 1 degrees of freedom, two-sided
// p-value from the Student t distribution (regularised incomplete beta). Matches
// scipy.stats.ttest_1samp.
#include <vector>

namespace bcisim::ml {

struct TTestResult {
  double mean = 0.0;
  double sd = 0.0;
  double t = 0.0;
  double dof = 0.0;
  double p_value = 0.0;  // two-sided
};

TTestResult one_sample_t_test(const std::vector<double>& sample, double mu);
// From summary statistics (the paper reports mean, SD and n only).
TTestResult one_sample_t_test_from_summary(double mean, double sd, int n, double mu);

// Welch's two-sample t-test (unequal variances; Welch 1947): t = (mean_b - mean_a) /
// sqrt(s_a^2/n_a + s_b^2/n_b) with the Welch-Satterthwaite degrees of freedom
// (s_a^2/n_a + s_b^2/n_b)^2 / ((s_a^2/n_a)^2/(n_a-1) + (s_b^2/n_b)^2/(n_b-1)) and the two-sided
// p-value. Matches scipy.stats.ttest_ind(a, b, equal_var=False) up to the sign of t (here b - a:
// "now minus baseline"). Needs n >= 2 in each sample (throws std::invalid_argument). When both
// samples have no spread, t and the dof are undefined: p is 1 for equal means, 0 otherwise (a
// change without any noise around it), with t = 0 or +-inf and dof = n_a + n_b - 2.
struct WelchTestResult {
  double mean_a = 0.0, mean_b = 0.0;
  double sd_a = 0.0, sd_b = 0.0;
  int n_a = 0, n_b = 0;
  double t = 0.0;
  double dof = 0.0;
  double p_value = 1.0;  // two-sided
};
WelchTestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace bcisim::ml
