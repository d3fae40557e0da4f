#include "models/dsp/ar_psd.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace bcisim::dsp {

std::vector<double> ar_psd(const ArModel& model, const std::vector<double>& freqs_hz, double fs_hz,
                           PsdSides sides) {
  if (!(fs_hz > 0.0)) throw std::invalid_argument("ar_psd: fs must be positive");
  const double period_s = 1.0 / fs_hz;
  std::vector<double> psd(freqs_hz.size());
  for (std::size_t i = 0; i < freqs_hz.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * freqs_hz[i] * period_s;  // rad/sample
    // Horner in z^-1 = e^{-jw}: 1 + z^-1 (a1 + z^-1 (a2 + ...)).
    std::complex<double> den = 0.0;
    const std::complex<double> zm1 = std::exp(std::complex<double>(0.0, -w));
    for (Eigen::Index k = model.a.size(); k-- > 0;) den = zm1 * (den + model.a(k));
    den += 1.0;
    double p = model.noise_variance * period_s / std::norm(den);
    const double f = std::abs(freqs_hz[i]);
    if (sides == PsdSides::kOneSided && f > 0.0 && f < fs_hz / 2.0) p *= 2.0;
    psd[i] = p;
  }
  return psd;
}

}  // namespace bcisim::dsp
