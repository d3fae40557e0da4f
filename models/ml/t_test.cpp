#include "models/ml/t_test.hpp"

#include <cmath>
#include <stdexcept>

#include "models/ml/special_functions.hpp"

namespace bcisim::ml {

TTestResult one_sample_t_test_from_summary(double mean, double sd, int n, double mu) {
  if (n < 2) throw std::invalid_argument("one_sample_t_test: need n >= 2");
  TTestResult r;
  r.mean = mean;
  r.sd = sd;
  r.dof = n - 1.0;
  r.t = (mean - mu) / (sd / std::sqrt(static_cast<double>(n)));
  r.p_value = student_t_two_sided_p(r.t, r.dof);
  return r;
}

TTestResult one_sample_t_test(const std::vector<double>& sample, double mu) {
  const auto n = sample.size();
  if (n < 2) throw std::invalid_argument("one_sample_t_test: need n >= 2");
  double mean = 0.0;
  for (double v : sample) mean += v;
  mean /= static_cast<double>(n);
  double ss = 0.0;
  for (double v : sample) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / static_cast<double>(n - 1));
  return one_sample_t_test_from_summary(mean, sd, static_cast<int>(n), mu);
}

}  // namespace bcisim::ml
