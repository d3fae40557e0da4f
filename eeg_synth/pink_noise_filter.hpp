#pragma once
// 1/f^beta noise by a cascade of first-order pole-zero sections (Corsini and Saletti 1988;
// Keshner 1982): a pole at p_k and a zero at z_k = p_k * r^(beta/2), with poles spaced by the
// ratio r, gives a power spectrum that falls by 10*beta dB per decade on average between the
// lowest pole and the highest zero, for any 0 < beta <= 2. One white input per process and a
// few multiply-adds per section: cheap enough to drive a dozen background dipoles per sample.
// Each section is discretised by the matched z-transform (pole e^(-2 pi p / fs)), so every
// coefficient follows from fs.
#include <vector>

namespace bcisim::eeg {

struct PoleZeroSection {
  double pole = 0.0;  // y[n] = x[n] - zero * x[n-1] + pole * y[n-1]
  double zero = 0.0;
};

class PinkNoiseFilter {
 public:
  static constexpr double kLowestPoleHz = 0.05;
  static constexpr double kPoleRatio = 2.5;
  static constexpr int kMaxSections = 12;

  PinkNoiseFilter() = default;
  // Sections for exponent beta at rate fs_hz; the output is scaled to unit RMS over
  // [band_lo_hz, band_hi_hz] for a unit-variance white input.
  PinkNoiseFilter(double beta, double fs_hz, double band_lo_hz = 1.0, double band_hi_hz = 40.0);

  double step(double x) {
    double v = x * gain_;
    for (int i = 0; i < n_; ++i) {
      const double y = v - zero_[i] * x_prev_[i] + pole_[i] * y_prev_[i];
      x_prev_[i] = v;
      y_prev_[i] = y;
      v = y;
    }
    return v;
  }
  // Power gain |H(f)|^2 including the scale (for tests and normalisation).
  double power_response(double f_hz) const;
  int sections() const { return n_; }

 private:
  int n_ = 0;
  double fs_hz_ = 0.0;
  double gain_ = 1.0;
  double pole_[kMaxSections] = {};
  double zero_[kMaxSections] = {};
  double x_prev_[kMaxSections] = {};
  double y_prev_[kMaxSections] = {};
};

}  // namespace bcisim::eeg
