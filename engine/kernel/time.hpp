#pragma once
// Simulation time: int64 nanoseconds behind a strong type (DESIGN.md, "The kernel").
//
// Why integers: a run must be bit-for-bit reproducible and periodic events must land exactly on
// offset + n * period after 10^7 periods. Floating-point time accumulated step by step drifts
// (0.001 is not representable in binary), so every time in bcisim is an exact integer count of
// nanoseconds, and sample/period times are computed from integer indices, never accumulated.
#include <compare>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace bcisim::kernel {

class Time {
 public:
  constexpr Time() = default;

  static constexpr Time from_ns(std::int64_t ns) { return Time(ns); }
  static constexpr Time from_us(std::int64_t us) { return Time(us * 1'000); }
  static constexpr Time from_ms(std::int64_t ms) { return Time(ms * 1'000'000); }
  static constexpr Time from_s(std::int64_t s) { return Time(s * 1'000'000'000); }
  // Converts a duration in seconds to the nearest nanosecond: where configuration enters the
  // run, and where a model hands a time back in seconds (the closed loop's latencies, reaction
  // times, crossing instants). Each such time is rounded once from its own value; times are
  // never accumulated in floating point (periodic events are offset + n * period).
  static Time from_seconds_rounded(double seconds);
  static constexpr Time max() { return Time(std::numeric_limits<std::int64_t>::max()); }

  constexpr std::int64_t ns() const { return ns_; }
  // Seconds as a double, for models that integrate in SI units. Computed from the integer each
  // time (no accumulation); exact for every multiple of 1 ns below 2^53 ns (about 104 days).
  constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  constexpr auto operator<=>(const Time&) const = default;
  constexpr Time operator+(Time o) const { return Time(ns_ + o.ns_); }
  constexpr Time operator-(Time o) const { return Time(ns_ - o.ns_); }
  constexpr Time& operator+=(Time o) { ns_ += o.ns_; return *this; }
  constexpr Time operator*(std::int64_t n) const { return Time(ns_ * n); }

 private:
  constexpr explicit Time(std::int64_t ns) : ns_(ns) {}
  std::int64_t ns_ = 0;
};

// Time of sample k at rate fs_hz: k * 1e9 / fs computed in integers. For the rates bcisim uses
// (128, 200, 250, 256, 512, 1000 Hz) 1e9 / fs is an integer, so this is exact; for other rates
// it is floor(k * 1e9 / fs), still exact for the k-th sample and free of drift.
constexpr Time sample_time(std::int64_t k, std::int64_t fs_hz) {
  // Split k to avoid overflow of k * 1e9 for long recordings: k = q * fs + r.
  const std::int64_t q = k / fs_hz;
  const std::int64_t r = k % fs_hz;
  return Time::from_ns(q * 1'000'000'000 + (r * 1'000'000'000) / fs_hz);
}

// Time of the n-th occurrence of a periodic event: offset + n * period, from the integer n.
constexpr Time periodic_time(Time offset, Time period, std::int64_t n) { return offset + period * n; }

}  // namespace bcisim::kernel
