#pragma once
// Phase-exact sinusoids for the generator (SSVEP harmonics, line interference).
#include <cmath>
#include <cstdint>
#include <numbers>

namespace bcisim::eeg {

// Fractional part of f * k / fs (cycles at sample k), in [0, 1).
inline double cycle_fraction(double f_hz, std::int64_t k, double fs) {
  const double x = f_hz * (static_cast<double>(k) / fs);
  return x - std::floor(x);
}

// cos/sin of 2 pi f k / fs + phase for consecutive samples k by complex rotation, re-anchored on
// the exact phase at every multiple of kAnchorSamples of the absolute sample index: the value at
// sample k depends only on k (not on where a block started), and rounding cannot accumulate.
class Rotor {
 public:
  static constexpr std::int64_t kAnchorSamples = 256;
  Rotor() = default;
  // Positioned at sample k; frequency in Hz, phase in rad, fs in Hz.
  Rotor(double f_hz, double phase, std::int64_t k, double fs)
      : f_(f_hz),
        phase_(phase),
        fs_(fs),
        dc_(std::cos(2.0 * std::numbers::pi * f_hz / fs)),
        ds_(std::sin(2.0 * std::numbers::pi * f_hz / fs)) {
    const std::int64_t anchor = k - k % kAnchorSamples;
    anchor_at(anchor);
    for (std::int64_t i = anchor; i < k; ++i) step();
    k_ = k;
  }
  double cos() const { return c_; }
  double sin() const { return s_; }
  std::int64_t sample() const { return k_; }  // the sample the values belong to
  double frequency_hz() const { return f_; }
  void advance() {
    ++k_;
    if (k_ % kAnchorSamples == 0) anchor_at(k_);
    else step();
  }

 private:
  void anchor_at(std::int64_t k) {
    const double theta = 2.0 * std::numbers::pi * cycle_fraction(f_, k, fs_) + phase_;
    c_ = std::cos(theta);
    s_ = std::sin(theta);
  }
  void step() {
    const double c2 = c_ * dc_ - s_ * ds_;
    s_ = s_ * dc_ + c_ * ds_;
    c_ = c2;
  }
  double f_ = 0.0, phase_ = 0.0, fs_ = 1.0, dc_ = 1.0, ds_ = 0.0;
  double c_ = 1.0, s_ = 0.0;
  std::int64_t k_ = -1;
};

}  // namespace bcisim::eeg
