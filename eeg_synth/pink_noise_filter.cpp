#include "eeg_synth/pink_noise_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bcisim::eeg {

PinkNoiseFilter::PinkNoiseFilter(double beta, double fs_hz, double band_lo_hz, double band_hi_hz) : fs_hz_(fs_hz) {
  if (!(beta > 0.0 && beta <= 2.0)) throw std::invalid_argument("PinkNoiseFilter: exponent must be in (0, 2]");
  if (!(fs_hz > 0.0)) throw std::invalid_argument("PinkNoiseFilter: fs must be > 0");
  const double top = 0.45 * fs_hz;
  double p = kLowestPoleHz;
  while (p < top && n_ < kMaxSections) {
    const double z = p * std::pow(kPoleRatio, 0.5 * beta);
    pole_[n_] = std::exp(-2.0 * std::numbers::pi * p / fs_hz);
    zero_[n_] = std::exp(-2.0 * std::numbers::pi * z / fs_hz);
    ++n_;
    p *= kPoleRatio;
  }
  // Unit RMS over the band: one-sided PSD of unit white noise is 2/fs per Hz.
  const double hi = std::min(band_hi_hz, 0.5 * fs_hz);
  const int grid = 2000;
  const double df = (hi - band_lo_hz) / grid;
  double power = 0.0;
  for (int i = 0; i < grid; ++i) power += power_response(band_lo_hz + (i + 0.5) * df) * df * 2.0 / fs_hz;
  gain_ = 1.0 / std::sqrt(power);
}

double PinkNoiseFilter::power_response(double f_hz) const {
  const double w = 2.0 * std::numbers::pi * f_hz / fs_hz_;
  const double c = std::cos(w);
  double h2 = gain_ * gain_;
  for (int i = 0; i < n_; ++i) {
    const double num = 1.0 - 2.0 * zero_[i] * c + zero_[i] * zero_[i];
    const double den = 1.0 - 2.0 * pole_[i] * c + pole_[i] * pole_[i];
    h2 *= num / den;
  }
  return h2;
}

}  // namespace bcisim::eeg
