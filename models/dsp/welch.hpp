#pragma once
// Welch power spectral density with scipy.signal.welch's defaults: periodic Hann window,
// nperseg = 256 (capped at the signal length), 50 % overlap (noverlap = nperseg / 2), constant
// detrend per segment, one-sided density in units^2/Hz (scale 1 / (fs sum w^2), doubled except at
// DC and, for even nperseg, Nyquist), mean over segments.
#include <vector>

#include <Eigen/Core>

namespace bcisim::dsp {

struct WelchOptions {
  int nperseg = 256;
  int noverlap = -1;  // -1: nperseg / 2
};

struct Spectrum {
  std::vector<double> freqs_hz;  // k fs / nperseg, k = 0..nperseg/2
  std::vector<double> psd;       // units^2 / Hz
};

Spectrum welch(const Eigen::Ref<const Eigen::VectorXd>& x, double fs_hz,
               const WelchOptions& options = {});

// Power in [f_lo_hz, f_hi_hz] as the sum of the density over the bins inside the band times the
// bin width (rectangle rule; units^2).
double band_power(const Spectrum& spectrum, double f_lo_hz, double f_hi_hz);

}  // namespace bcisim::dsp
