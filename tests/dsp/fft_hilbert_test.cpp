#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "models/dsp/fft.hpp"
#include "models/dsp/hilbert.hpp"
#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

using Complex = std::complex<double>;

std::vector<Complex> direct_dft(const std::vector<Complex>& x) {
  const std::size_t n = x.size();
  std::vector<Complex> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t t = 0; t < n; ++t) {
      out[k] += x[t] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>((k * t) % n) /
                                           static_cast<double>(n));
    }
  }
  return out;
}

TEST(Fft, MatchesTheDirectDftForAnyLength) {
  for (std::size_t n : {1u, 2u, 3u, 5u, 8u, 12u, 17u, 64u, 100u, 200u, 250u, 333u, 400u}) {
    const Eigen::VectorXd re = testing::white_noise(static_cast<Eigen::Index>(n), n);
    const Eigen::VectorXd im = testing::white_noise(static_cast<Eigen::Index>(n), n + 1000);
    std::vector<Complex> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = {re(static_cast<Eigen::Index>(i)), im(static_cast<Eigen::Index>(i))};
    const auto fast = fft(x);
    const auto slow = direct_dft(x);
    double err = 0.0;
    for (std::size_t k = 0; k < n; ++k) err = std::max(err, std::abs(fast[k] - slow[k]));
    EXPECT_LT(err, 1e-11 * std::sqrt(static_cast<double>(n))) << n;
    const auto back = ifft(fast);
    for (std::size_t i = 0; i < n; ++i) EXPECT_LT(std::abs(back[i] - x[i]), 1e-13) << n;
  }
}

TEST(Hilbert, AnalyticSignalOfACosineIsTheComplexExponential) {
  // cos(w n) with a whole number of periods in the window -> exp(j w n) exactly.
  for (Eigen::Index n : {200, 250, 256, 333}) {
    const double w = 2.0 * std::numbers::pi * 7.0 / static_cast<double>(n);
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) x(i) = std::cos(w * i + 0.4);
    const auto z = analytic_signal(x);
    for (Eigen::Index i = 0; i < n; ++i) {
      EXPECT_LT(std::abs(z[static_cast<std::size_t>(i)] - std::polar(1.0, w * i + 0.4)), 1e-12) << n;
    }
  }
}

TEST(Hilbert, RealPartIsTheSignalAndRowsAreIndependent) {
  Eigen::MatrixXd x(2, 201);
  x.row(0) = testing::white_noise(201, 1).transpose();
  x.row(1) = testing::white_noise(201, 2).transpose();
  const Eigen::MatrixXcd z = analytic_signal_rows(x);
  EXPECT_LT((z.real() - x).cwiseAbs().maxCoeff(), 1e-13);
  const auto z1 = analytic_signal(Eigen::VectorXd(x.row(1).transpose()));
  for (Eigen::Index t = 0; t < 201; ++t) EXPECT_EQ(z(1, t), z1[static_cast<std::size_t>(t)]);
}

}  // namespace
}  // namespace bcisim::dsp
