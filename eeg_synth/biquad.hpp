#pragma once
// Second-order IIR section (transposed direct form II) with Butterworth low- and high-pass
// designs by the bilinear transform with pre-warping (the standard analogue prototype
// s^2 + sqrt(2) s + 1 mapped with K = tan(pi fc / fs)). Used to band-limit the chewing EMG
// below fs/2; all coefficients follow from fs.
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bcisim::eeg {

class Biquad {
 public:
  Biquad() = default;
  static Biquad butterworth_lowpass(double fc_hz, double fs_hz) { return design(fc_hz, fs_hz, false); }
  static Biquad butterworth_highpass(double fc_hz, double fs_hz) { return design(fc_hz, fs_hz, true); }

  double step(double x) {
    const double y = b0_ * x + s1_;
    s1_ = b1_ * x - a1_ * y + s2_;
    s2_ = b2_ * x - a2_ * y;
    return y;
  }
  void reset() { s1_ = s2_ = 0.0; }

 private:
  static Biquad design(double fc_hz, double fs_hz, bool highpass) {
    if (!(fc_hz > 0.0 && fc_hz < 0.5 * fs_hz)) throw std::invalid_argument("Biquad: need 0 < fc < fs/2");
    const double k = std::tan(std::numbers::pi * fc_hz / fs_hz);
    const double q = std::numbers::sqrt2;
    const double norm = 1.0 / (1.0 + q * k + k * k);
    Biquad b;
    if (highpass) {
      b.b0_ = norm;
      b.b1_ = -2.0 * norm;
      b.b2_ = norm;
    } else {
      b.b0_ = k * k * norm;
      b.b1_ = 2.0 * k * k * norm;
      b.b2_ = k * k * norm;
    }
    b.a1_ = 2.0 * (k * k - 1.0) * norm;
    b.a2_ = (1.0 - q * k + k * k) * norm;
    return b;
  }
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double s1_ = 0.0, s2_ = 0.0;
};

}  // namespace bcisim::eeg
