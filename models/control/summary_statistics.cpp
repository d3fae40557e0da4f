#include "models/control/summary_statistics.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "models/ml/student_t.hpp"

namespace bcisim::control {

std::optional<Summary> summarize(std::span<const double> values) {
  if (values.empty()) return std::nullopt;
  for (const double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("summarize: non-finite value");
  const std::size_t n = values.size();
  double sum = 0.0;
  for (const double v : values) sum += v;
  Summary s;
  s.n = n;
  s.mean = sum / double(n);
  if (n == 1) return s;  // sd 0, no CI (0 dof)
  // Two passes (mean first), so that a large common offset does not cancel the spread.
  double ss = 0.0;
  for (const double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / double(n - 1));
  s.ci95_half_width = ml::student_t_quantile(0.975, int(n - 1)) * s.sd / std::sqrt(double(n));
  return s;
}

SummaryWithExclusions summarize_present(std::span<const std::optional<double>> values) {
  std::vector<double> present;
  present.reserve(values.size());
  SummaryWithExclusions out;
  for (const std::optional<double>& v : values) {
    if (v)
      present.push_back(*v);
    else
      ++out.excluded;
  }
  out.summary = summarize(present);
  return out;
}

}  // namespace bcisim::control
