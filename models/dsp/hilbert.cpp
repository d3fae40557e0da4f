#include "models/dsp/hilbert.hpp"

#include <stdexcept>

#include "models/dsp/fft.hpp"

namespace bcisim::dsp {

std::vector<std::complex<double>> analytic_signal(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const auto n = static_cast<std::size_t>(x.size());
  if (n == 0) throw std::invalid_argument("analytic_signal: empty signal");
  std::vector<std::complex<double>> spectrum(n);
  for (std::size_t i = 0; i < n; ++i) spectrum[i] = x(static_cast<Eigen::Index>(i));
  spectrum = fft(spectrum);
  // h: 1 at DC, 2 for 1 <= k < N/2 (k < (N+1)/2 for odd N), 1 at N/2 for even N, 0 above.
  const std::size_t positive_end = (n % 2 == 0) ? n / 2 : (n + 1) / 2;
  for (std::size_t k = 1; k < positive_end; ++k) spectrum[k] *= 2.0;
  for (std::size_t k = positive_end + (n % 2 == 0 ? 1 : 0); k < n; ++k) spectrum[k] = 0.0;
  return ifft(spectrum);
}

Eigen::MatrixXcd analytic_signal_rows(const Eigen::Ref<const Eigen::MatrixXd>& x) {
  Eigen::MatrixXcd out(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.rows(); ++c) {
    const Eigen::VectorXd row = x.row(c).transpose();
    const auto z = analytic_signal(row);
    for (Eigen::Index t = 0; t < x.cols(); ++t) out(c, t) = z[static_cast<std::size_t>(t)];
  }
  return out;
}

}  // namespace bcisim::dsp
