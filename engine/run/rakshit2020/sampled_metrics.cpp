#include "engine/run/rakshit2020/sampled_metrics.hpp"

#include <cmath>
#include <stdexcept>

namespace bcisim::run {

std::optional<double> first_crossing_time(std::span<const double> t, std::span<const double> y, double level,
                                          std::size_t from) {
  if (t.size() != y.size()) throw std::invalid_argument("first_crossing_time: t and y differ in length");
  for (std::size_t k = from; k < y.size(); ++k) {
    if (y[k] == level) return t[k];
    if (k > from && (y[k - 1] - level) * (y[k] - level) < 0.0) {
      const double frac = (level - y[k - 1]) / (y[k] - y[k - 1]);
      return t[k - 1] + frac * (t[k] - t[k - 1]);
    }
  }
  return std::nullopt;
}

std::optional<double> settling_time(std::span<const double> t, std::span<const double> y, double target, double band,
                                    double t_start) {
  if (t.size() != y.size()) throw std::invalid_argument("settling_time: t and y differ in length");
  if (t.empty()) return std::nullopt;
  auto inside = [&](std::size_t k) { return std::fabs(y[k] - target) <= band; };
  if (!inside(y.size() - 1)) return std::nullopt;
  // Walk back to the last sample outside the band.
  std::size_t k = y.size() - 1;
  while (k > 0 && inside(k - 1) && t[k - 1] >= t_start) --k;
  if (k == 0 || t[k - 1] < t_start) return 0.0;  // inside the band from t_start on
  // y[k-1] is outside, y[k] inside: interpolate where |y - target| = band.
  const double edge = y[k - 1] > target ? target + band : target - band;
  const double frac = (edge - y[k - 1]) / (y[k] - y[k - 1]);
  return t[k - 1] + frac * (t[k] - t[k - 1]) - t_start;
}

}  // namespace bcisim::run
