#pragma once
// Analytic signal x + j H{x} by the FFT, as scipy.signal.hilbert: X = FFT(x); keep DC (and the
// Nyquist bin for even N), double the positive frequencies, zero the negative ones; inverse FFT.
// Any length N (Bluestein for non powers of two). Used by the phase-sensitive CSP (paper 1,
// Appendix A) for complex covariances.
#include <complex>
#include <vector>

#include <Eigen/Core>

namespace bcisim::dsp {

std::vector<std::complex<double>> analytic_signal(const Eigen::Ref<const Eigen::VectorXd>& x);

// Row-wise on a channels x samples block.
Eigen::MatrixXcd analytic_signal_rows(const Eigen::Ref<const Eigen::MatrixXd>& x);

}  // namespace bcisim::dsp
