#include "engine/kernel/time.hpp"

#include <cmath>
#include <string>

namespace bcisim::kernel {

Time Time::from_seconds_rounded(double seconds) {
  if (!std::isfinite(seconds)) throw std::invalid_argument("time in seconds is not finite");
  const double ns = std::nearbyint(seconds * 1e9);
  // 9.2e18 ns is about 292 years; anything beyond is a configuration error, not a time.
  if (std::fabs(ns) > 9.0e18) throw std::out_of_range("time " + std::to_string(seconds) + " s is out of range");
  return Time(static_cast<std::int64_t>(ns));
}

}  // namespace bcisim::kernel
