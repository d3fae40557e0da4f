#include "models/dsp/sos_filter.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "models/dsp/iir_design.hpp"
#include "models/dsp/sos_filtfilt.hpp"
#include "models/dsp/sos_freqz.hpp"
#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

Sos mi_band() { return design_ellip(3, 1.0, 60.0, {BandType::kBandpass, 8.0, 24.0}, 200.0); }
Sos ssvep_band() { return design_ellip(3, 1.0, 60.0, {BandType::kBandpass, 0.1, 30.0}, 200.0); }

// Direct form I of the expanded transfer function (product of the sections' polynomials): an
// implementation independent of the DF2T cascade.
Eigen::VectorXd direct_form_one(const Sos& sos, const Eigen::VectorXd& x) {
  Eigen::VectorXd b = Eigen::VectorXd::Ones(1), a = Eigen::VectorXd::Ones(1);
  for (Eigen::Index s = 0; s < sos.rows(); ++s) {
    Eigen::VectorXd nb = Eigen::VectorXd::Zero(b.size() + 2), na = Eigen::VectorXd::Zero(a.size() + 2);
    for (Eigen::Index i = 0; i < b.size(); ++i) {
      for (int j = 0; j < 3; ++j) {
        nb(i + j) += b(i) * sos(s, j);
        na(i + j) += a(i) * sos(s, 3 + j);
      }
    }
    b = nb;
    a = na;
  }
  Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
  for (Eigen::Index n = 0; n < x.size(); ++n) {
    double acc = 0.0;
    for (Eigen::Index k = 0; k < b.size() && k <= n; ++k) acc += b(k) * x(n - k) - (k ? a(k) * y(n - k) : 0.0);
    y(n) = acc;
  }
  return y;
}

TEST(SosFilter, ImpulseResponseMatchesDirectFormOfTheExpandedTransferFunction) {
  for (const Sos& sos : {mi_band(), ssvep_band()}) {
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(600);
    delta(0) = 1.0;
    const Eigen::VectorXd h = sosfilt(sos, delta);
    const Eigen::VectorXd h_ref = direct_form_one(sos, delta);
    // The expanded 6th-order polynomials are ill-conditioned for poles near z = 1 (0.1 Hz edge),
    // which is why filters run in sections; agreement to 1e-9 of the peak is all DF1 can give.
    EXPECT_LT((h - h_ref).cwiseAbs().maxCoeff(), 1e-9 * h.cwiseAbs().maxCoeff());
  }
}

TEST(SosFilter, OutputIsTheConvolutionWithTheImpulseResponse) {
  const Sos sos = mi_band();
  const Eigen::Index n = 400;
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  delta(0) = 1.0;
  const Eigen::VectorXd h = sosfilt(sos, delta);
  const Eigen::VectorXd x = testing::white_noise(n, 11);
  const Eigen::VectorXd y = sosfilt(sos, x);
  for (Eigen::Index t = 0; t < n; ++t) {
    double acc = 0.0;
    for (Eigen::Index k = 0; k <= t; ++k) acc += h(k) * x(t - k);
    EXPECT_NEAR(y(t), acc, 1e-12);
  }
}

TEST(SosFilter, BlocksOfAnyLengthEqualOneShotFiltering) {
  const Sos sos = ssvep_band();
  const Eigen::Index n = 1000;
  Eigen::MatrixXd x(9, n);
  for (int c = 0; c < 9; ++c) x.row(c) = testing::white_noise(n, 100 + c).transpose();
  SosFilter online(sos, 9);
  Eigen::MatrixXd y(9, n);
  Eigen::Index start = 0;
  for (Eigen::Index len : {1, 7, 200, 1, 391, 400}) {
    online.process(x.middleCols(start, len), y.middleCols(start, len));
    start += len;
  }
  ASSERT_EQ(start, n);
  for (int c = 0; c < 9; ++c) {
    const Eigen::VectorXd ref = sosfilt(sos, Eigen::VectorXd(x.row(c).transpose()));
    EXPECT_EQ((y.row(c).transpose() - ref).cwiseAbs().maxCoeff(), 0.0);  // bit-identical
  }
  // The sample API continues the same state.
  SosFilter by_sample(sos, 9);
  for (Eigen::Index t = 0; t < n; ++t) EXPECT_EQ(by_sample.process_sample(4, x(4, t)), y(4, t));
  online.reset();
  EXPECT_EQ(online.state().cwiseAbs().maxCoeff(), 0.0);
}

TEST(SosFilter, InPlaceEqualsOutOfPlace) {
  const Sos sos = mi_band();
  Eigen::MatrixXd x(2, 300);
  x.row(0) = testing::white_noise(300, 5).transpose();
  x.row(1) = testing::white_noise(300, 6).transpose();
  SosFilter a(sos, 2), b(sos, 2);
  Eigen::MatrixXd y(2, 300);
  a.process(x, y);
  b.process_in_place(x);
  EXPECT_EQ((x - y).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SosFiltFilt, ZeroPhaseGainIsMagnitudeSquared) {
  const Sos sos = mi_band();
  const double fs = 200.0;
  for (double f : {12.0, 16.0, 20.0}) {
    Eigen::VectorXd x(2000);
    for (Eigen::Index i = 0; i < x.size(); ++i) x(i) = std::sin(2.0 * std::numbers::pi * f * i / fs + 0.3);
    const Eigen::VectorXd y = sosfiltfilt(sos, x);
    const double g2 = std::norm(sos_freqz(sos, {f}, fs)[0]);
    // Away from the ends (transients), the output is |H|^2 times the input, in phase.
    const Eigen::VectorXd mid = (y - g2 * x).segment(500, 1000);
    EXPECT_LT(mid.cwiseAbs().maxCoeff(), 1e-6) << f;
  }
}

TEST(SosFiltFilt, SymmetricImpulseResponse) {
  // Zero phase <=> the forward-backward impulse response is even about the impulse.
  const Sos sos = mi_band();
  // Long enough that the forward response has died out before the far end's padding.
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(4001);
  delta(2000) = 1.0;
  const Eigen::VectorXd y = sosfiltfilt(sos, delta);
  for (int k = 1; k < 300; ++k) EXPECT_NEAR(y(2000 + k), y(2000 - k), 1e-14);
}

TEST(SosFiltFilt, ZiGivesTheStepSteadyState) {
  const Sos sos = design_ellip(4, 0.5, 40.0, {BandType::kLowpass, 20.0, 0.0}, 200.0);
  Eigen::MatrixX2d zi = sosfilt_zi(sos) * 2.5;
  const Eigen::VectorXd y = sosfilt(sos, Eigen::VectorXd::Constant(50, 2.5), zi);
  const double dc = std::abs(sos_freqz(sos, {0.0}, 200.0)[0]);
  for (Eigen::Index i = 0; i < y.size(); ++i) EXPECT_NEAR(y(i), 2.5 * dc, 1e-12);
}

TEST(SosFiltFilt, PadLengthAndShortSignals) {
  const Sos sos = mi_band();
  EXPECT_EQ(sosfiltfilt_padlen(sos), 3 * (2 * 3 + 1));
  EXPECT_THROW(sosfiltfilt(sos, Eigen::VectorXd::Zero(21)), std::invalid_argument);
  EXPECT_NO_THROW(sosfiltfilt(sos, Eigen::VectorXd::Zero(22)));
}

}  // namespace
}  // namespace bcisim::dsp
