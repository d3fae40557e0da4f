#pragma once
// Narrow-band rhythm (alpha, mu, beta) as an AR(2) resonator driven by white noise: the EEG
// rhythms are well described by low-order AR processes (Franaszczuk and Blinowska 1985; Lopes da
// Silva's alpha model), and, unlike a sinusoid, their amplitude and phase wander from cycle to
// cycle, which is what the MI decoders must cope with. Poles at r e^(+-j theta), with
// theta = 2 pi f0 / fs and r = e^(-pi B / fs) for a -3 dB bandwidth of about B Hz; the output is
// scaled to unit variance (analytic AR(2) variance), so the amplitude parameter is an RMS.
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bcisim::eeg {

class Resonator {
 public:
  Resonator() = default;
  Resonator(double f0_hz, double bandwidth_hz, double fs_hz) {
    if (!(f0_hz > 0.0 && f0_hz < 0.5 * fs_hz) || !(bandwidth_hz > 0.0))
      throw std::invalid_argument("Resonator: need 0 < f0 < fs/2 and bandwidth > 0");
    const double r = std::exp(-std::numbers::pi * bandwidth_hz / fs_hz);
    const double theta = 2.0 * std::numbers::pi * f0_hz / fs_hz;
    a1_ = 2.0 * r * std::cos(theta);
    a2_ = -r * r;
    // Variance of y[n] = a1 y[n-1] + a2 y[n-2] + w[n] for unit-variance w (Box and Jenkins):
    // (1 - a2) / ((1 + a2) ((1 - a2)^2 - a1^2)).
    const double var = (1.0 - a2_) / ((1.0 + a2_) * ((1.0 - a2_) * (1.0 - a2_) - a1_ * a1_));
    b_ = 1.0 / std::sqrt(var);
  }
  double step(double w) {
    const double y = a1_ * y1_ + a2_ * y2_ + b_ * w;
    y2_ = y1_;
    y1_ = y;
    return y;
  }

 private:
  double a1_ = 0.0, a2_ = 0.0, b_ = 0.0;
  double y1_ = 0.0, y2_ = 0.0;
};

}  // namespace bcisim::eeg
