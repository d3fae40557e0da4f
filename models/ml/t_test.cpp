#include "models/ml/t_test.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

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

namespace {

// Mean and sample SD (n - 1 denominator), two passes.
std::pair<double, double> mean_and_sd(const std::vector<double>& sample) {
  const auto n = static_cast<double>(sample.size());
  double mean = 0.0;
  for (double v : sample) mean += v;
  mean /= n;
  double ss = 0.0;
  for (double v : sample) ss += (v - mean) * (v - mean);
  return {mean, std::sqrt(ss / (n - 1.0))};
}

}  // namespace

TTestResult one_sample_t_test(const std::vector<double>& sample, double mu) {
  const auto n = sample.size();
  if (n < 2) throw std::invalid_argument("one_sample_t_test: need n >= 2");
  const auto [mean, sd] = mean_and_sd(sample);
  return one_sample_t_test_from_summary(mean, sd, static_cast<int>(n), mu);
}

WelchTestResult welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) throw std::invalid_argument("welch_t_test: need n >= 2 in each sample");
  WelchTestResult r;
  std::tie(r.mean_a, r.sd_a) = mean_and_sd(a);
  std::tie(r.mean_b, r.sd_b) = mean_and_sd(b);
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  const double va = r.sd_a * r.sd_a / r.n_a;  // squared standard errors of the means
  const double vb = r.sd_b * r.sd_b / r.n_b;
  const double diff = r.mean_b - r.mean_a;
  if (va + vb == 0.0) {
    r.dof = r.n_a + r.n_b - 2.0;
    r.t = diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    r.p_value = diff == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = diff / std::sqrt(va + vb);
  r.dof = (va + vb) * (va + vb) / (va * va / (r.n_a - 1.0) + vb * vb / (r.n_b - 1.0));
  r.p_value = student_t_two_sided_p(r.t, r.dof);
  return r;
}

}  // namespace bcisim::ml
