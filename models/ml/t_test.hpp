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

}  // namespace bcisim::ml
