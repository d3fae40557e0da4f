#include "models/dsp/welch.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "models/dsp/fft.hpp"

namespace bcisim::dsp {

Spectrum welch(const Eigen::Ref<const Eigen::VectorXd>& x, double fs_hz,
               const WelchOptions& options) {
  const Eigen::Index n = x.size();
  if (n < 1) throw std::invalid_argument("welch: empty signal");
  const Eigen::Index nperseg = std::min<Eigen::Index>(options.nperseg, n);
  const Eigen::Index noverlap = options.noverlap < 0 ? nperseg / 2 : options.noverlap;
  if (noverlap >= nperseg) throw std::invalid_argument("welch: noverlap must be < nperseg");
  const Eigen::Index step = nperseg - noverlap;

  // Periodic ("DFT-even") Hann window, scipy.signal.get_window('hann', nperseg).
  Eigen::VectorXd window(nperseg);
  for (Eigen::Index i = 0; i < nperseg; ++i) {
    window(i) = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                     static_cast<double>(nperseg));
  }
  const double scale = 1.0 / (fs_hz * window.squaredNorm());
  const Eigen::Index n_freqs = nperseg / 2 + 1;
  Spectrum out;
  out.psd.assign(static_cast<std::size_t>(n_freqs), 0.0);
  for (Eigen::Index k = 0; k < n_freqs; ++k) {
    out.freqs_hz.push_back(static_cast<double>(k) * fs_hz / static_cast<double>(nperseg));
  }
  const Eigen::Index n_segments = (n - nperseg) / step + 1;
  std::vector<std::complex<double>> buf(static_cast<std::size_t>(nperseg));
  for (Eigen::Index s = 0; s < n_segments; ++s) {
    const auto seg = x.segment(s * step, nperseg);
    const double mean = seg.mean();
    for (Eigen::Index i = 0; i < nperseg; ++i) buf[static_cast<std::size_t>(i)] = (seg(i) - mean) * window(i);
    const auto spec = fft(buf);
    for (Eigen::Index k = 0; k < n_freqs; ++k) {
      double p = std::norm(spec[static_cast<std::size_t>(k)]) * scale;
      const bool nyquist = nperseg % 2 == 0 && k == nperseg / 2;
      if (k != 0 && !nyquist) p *= 2.0;
      out.psd[static_cast<std::size_t>(k)] += p;
    }
  }
  for (auto& p : out.psd) p /= static_cast<double>(n_segments);
  return out;
}

double band_power(const Spectrum& spectrum, double f_lo_hz, double f_hi_hz) {
  if (spectrum.freqs_hz.size() < 2) throw std::invalid_argument("band_power: too few bins");
  const double df = spectrum.freqs_hz[1] - spectrum.freqs_hz[0];
  double sum = 0.0;
  for (std::size_t k = 0; k < spectrum.freqs_hz.size(); ++k) {
    if (spectrum.freqs_hz[k] >= f_lo_hz && spectrum.freqs_hz[k] <= f_hi_hz) sum += spectrum.psd[k];
  }
  return sum * df;
}

}  // namespace bcisim::dsp
