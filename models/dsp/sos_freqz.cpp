#include "models/dsp/sos_freqz.hpp"

#include <cmath>
#include <numbers>

namespace bcisim::dsp {

std::vector<std::complex<double>> sos_freqz(const Sos& sos, const std::vector<double>& freqs_hz,
                                            double fs_hz) {
  std::vector<std::complex<double>> h(freqs_hz.size(), 1.0);
  for (std::size_t i = 0; i < freqs_hz.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * freqs_hz[i] / fs_hz;  // rad/sample
    const std::complex<double> zm1 = std::exp(std::complex<double>(0.0, -w));
    for (Eigen::Index s = 0; s < sos.rows(); ++s) {
      // Horner in z^-1, lowest power first as numpy.polynomial.polyval.
      const std::complex<double> num = sos(s, 0) + zm1 * (sos(s, 1) + zm1 * sos(s, 2));
      const std::complex<double> den = sos(s, 3) + zm1 * (sos(s, 4) + zm1 * sos(s, 5));
      h[i] *= num / den;
    }
  }
  return h;
}

}  // namespace bcisim::dsp
