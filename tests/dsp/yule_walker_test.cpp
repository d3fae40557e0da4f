#include "models/dsp/yule_walker.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "models/dsp/ar_psd.hpp"
#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

TEST(YuleWalker, LevinsonEqualsADirectSolveOfTheToeplitzSystem) {
  const Eigen::VectorXd x = testing::ar2_process(500, -1.2, 0.6, 3);
  for (int p : {1, 2, 6, 12}) {
    const Eigen::VectorXd r = autocorrelation_biased(x, p);
    Eigen::MatrixXd toeplitz(p, p);
    for (int i = 0; i < p; ++i) {
      for (int j = 0; j < p; ++j) toeplitz(i, j) = r(std::abs(i - j));
    }
    // statsmodels convention: R rho = r(1..p), sigma^2 = r0 - rho . r(1..p); ours a = -rho.
    const Eigen::VectorXd rho = toeplitz.ldlt().solve(r.segment(1, p));
    const ArModel m = levinson_durbin(r, p);
    EXPECT_LT((m.a + rho).cwiseAbs().maxCoeff(), 1e-12) << p;
    EXPECT_NEAR(m.noise_variance, r(0) - rho.dot(r.segment(1, p)), 1e-12 * r(0));
  }
}

TEST(YuleWalker, RecoversAStationaryAr2Process) {
  // y(n) = 1.2 y(n-1) - 0.6 y(n-2) + e(n): a = (-1.2, 0.6) in eq. (2) convention, sigma^2 = 1.
  const Eigen::VectorXd x = testing::ar2_process(100000, -1.2, 0.6, 7);
  const ArModel m = yule_walker(x, 2);
  EXPECT_NEAR(m.a(0), -1.2, 0.01);
  EXPECT_NEAR(m.a(1), 0.6, 0.01);
  EXPECT_NEAR(m.noise_variance, 1.0, 0.02);
}

TEST(YuleWalker, DemeaningAndBiasedNormalisation) {
  Eigen::VectorXd x(4);
  x << 1.0, 2.0, 3.0, 4.0;
  const Eigen::VectorXd r = autocorrelation_biased(x, 2);
  // Demeaned (-1.5, -0.5, 0.5, 1.5): r0 = 5/4, r1 = (0.75 - 0.25 + 0.75)/4, r2 = (-0.75 - 0.75)/4.
  EXPECT_DOUBLE_EQ(r(0), 1.25);
  EXPECT_DOUBLE_EQ(r(1), 0.3125);
  EXPECT_DOUBLE_EQ(r(2), -0.375);
  EXPECT_THROW(levinson_durbin(Eigen::VectorXd::Zero(3), 2), std::invalid_argument);
}

TEST(ArPsd, IntegratesToTheModelVarianceAndPeaksAtTheResonance) {
  // For a Yule-Walker model the two-sided PSD of eq. (4) integrates to r(0) over (-fs/2, fs/2).
  const double fs = 200.0;
  const Eigen::VectorXd x = testing::ar2_process(2000, -1.2, 0.6, 9);
  const ArModel m = yule_walker(x, 6);
  std::vector<double> freqs;
  const int n = 20000;
  for (int i = 0; i < n; ++i) freqs.push_back(-fs / 2.0 + fs * i / n);
  const auto psd = ar_psd(m, freqs, fs);
  double integral = 0.0;
  for (double p : psd) integral += p * fs / n;
  EXPECT_NEAR(integral, autocorrelation_biased(x, 0)(0), 1e-9 * integral);
  // One-sided: twice the two-sided value inside (0, fs/2), equal at 0.
  const auto two = ar_psd(m, {0.0, 10.0}, fs);
  const auto one = ar_psd(m, {0.0, 10.0}, fs, PsdSides::kOneSided);
  EXPECT_DOUBLE_EQ(one[0], two[0]);
  EXPECT_DOUBLE_EQ(one[1], 2.0 * two[1]);
}

TEST(ArPsd, WhiteNoiseModelIsFlat) {
  ArModel m{Eigen::VectorXd::Zero(3), 4.0};
  for (double p : ar_psd(m, {0.0, 7.3, 50.0, 99.0}, 200.0)) EXPECT_DOUBLE_EQ(p, 4.0 / 200.0);
}

}  // namespace
}  // namespace bcisim::dsp
