#include "models/dsp/iir_design.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "models/dsp/analog_prototypes.hpp"
#include "models/dsp/elliptic_functions.hpp"
#include "models/dsp/sos_freqz.hpp"

namespace bcisim::dsp {
namespace {

constexpr double kRp = 1.0;   // dB, paper Sec. III
constexpr double kRs = 60.0;  // dB

struct Case {
  double f1_hz;
  double f2_hz;
  double fs_hz;
};

// The paper's three bands (Sec. III.B-D) at 200 Hz and other amplifier rates.
const std::vector<Case> kCases = {{0.1, 30.0, 200.0}, {8.0, 24.0, 200.0}, {0.1, 10.0, 200.0},
                                  {0.1, 30.0, 512.0}, {8.0, 24.0, 128.0}, {0.1, 10.0, 250.0}};

double gain_db(const Sos& sos, double f_hz, double fs_hz) {
  return 20.0 * std::log10(std::abs(sos_freqz(sos, {f_hz}, fs_hz)[0]));
}

// Digital stopband edges of the bandpass: the analogue prototype's stopband starts at 1/k
// (k^2 from the degree equation); a bandpass maps Omega to |W^2 - wo^2| / (W bw) and the bilinear
// transform at fs' = 2 maps W = 4 tan(pi f / fs) back to f.
std::pair<double, double> stopband_edges(int n, const Case& c) {
  const double eps_sq = std::pow(10.0, 0.1 * kRp) - 1.0;
  const double m1 = eps_sq / (std::pow(10.0, 0.1 * kRs) - 1.0);
  const double ws = 1.0 / std::sqrt(elliptic_degree(n, m1));
  const auto warp = [&](double f) { return 4.0 * std::tan(std::numbers::pi * f / c.fs_hz); };
  const double w1 = warp(c.f1_hz), w2 = warp(c.f2_hz);
  const double bw = w2 - w1, wo2 = w1 * w2;
  // W^2 -+ ws bw W - wo^2 = 0, positive roots.
  const double hi = (ws * bw + std::sqrt(ws * ws * bw * bw + 4.0 * wo2)) / 2.0;
  const double lo = (-ws * bw + std::sqrt(ws * ws * bw * bw + 4.0 * wo2)) / 2.0;
  const auto unwarp = [&](double w) { return c.fs_hz / std::numbers::pi * std::atan(w / 4.0); };
  return {unwarp(lo), unwarp(hi)};
}

TEST(IirDesign, BandpassOfOrderNHasNSectionsAndNormalisedDenominators) {
  const Sos sos = design_ellip(3, kRp, kRs, {BandType::kBandpass, 8.0, 24.0}, 200.0);
  ASSERT_EQ(sos.rows(), 3);
  for (Eigen::Index s = 0; s < sos.rows(); ++s) EXPECT_EQ(sos(s, 3), 1.0);
}

TEST(IirDesign, PassbandRippleAndStopbandAttenuationMeasuredOnTheResponse) {
  for (const Case& c : kCases) {
    const Sos sos = design_ellip(3, kRp, kRs, {BandType::kBandpass, c.f1_hz, c.f2_hz}, c.fs_hz);
    double pass_max = -1e9, pass_min = 1e9;
    constexpr int kGrid = 4000;
    for (int i = 0; i <= kGrid; ++i) {
      const double f = c.f1_hz + (c.f2_hz - c.f1_hz) * i / kGrid;
      const double g = gain_db(sos, f, c.fs_hz);
      pass_max = std::max(pass_max, g);
      pass_min = std::min(pass_min, g);
    }
    EXPECT_LE(pass_max, 1e-9) << c.f1_hz << "-" << c.f2_hz << " @ " << c.fs_hz;
    EXPECT_NEAR(pass_max, 0.0, 1e-3);  // the ripple peaks touch 0 dB
    EXPECT_GE(pass_min, -kRp - 1e-9);
    // Stopband: every frequency beyond the stopband edges is at least rs down.
    const auto [s_lo, s_hi] = stopband_edges(3, c);
    ASSERT_LT(s_lo, c.f1_hz);
    ASSERT_GT(s_hi, c.f2_hz);
    double stop_max = -1e9;
    for (int i = 0; i <= kGrid; ++i) {
      const double f_lo = s_lo * i / kGrid;
      const double f_hi = s_hi + (c.fs_hz / 2.0 - s_hi) * i / kGrid;
      stop_max = std::max({stop_max, gain_db(sos, f_lo, c.fs_hz), gain_db(sos, f_hi, c.fs_hz)});
    }
    EXPECT_LE(stop_max, -kRs + 1e-6) << c.f1_hz << "-" << c.f2_hz << " @ " << c.fs_hz;
    EXPECT_NEAR(stop_max, -kRs, 1e-3);  // equiripple: the stopband lobes reach -rs
  }
}

TEST(IirDesign, EdgesAreWhereTheGainLeavesTheRipple) {
  const Sos sos = design_ellip(3, kRp, kRs, {BandType::kBandpass, 8.0, 24.0}, 200.0);
  EXPECT_NEAR(gain_db(sos, 8.0, 200.0), -kRp, 1e-9);
  EXPECT_NEAR(gain_db(sos, 24.0, 200.0), -kRp, 1e-9);
}

TEST(IirDesign, AllPolesInsideTheUnitCircle) {
  for (const Case& c : kCases) {
    const Sos sos = design_ellip(3, kRp, kRs, {BandType::kBandpass, c.f1_hz, c.f2_hz}, c.fs_hz);
    for (Eigen::Index s = 0; s < sos.rows(); ++s) {
      // Roots of z^2 + a1 z + a2.
      const std::complex<double> a1 = sos(s, 4), a2 = sos(s, 5);
      const std::complex<double> d = std::sqrt(a1 * a1 - 4.0 * a2);
      EXPECT_LT(std::abs((-a1 + d) / 2.0), 1.0);
      EXPECT_LT(std::abs((-a1 - d) / 2.0), 1.0);
    }
  }
}

TEST(IirDesign, PrototypeGainConvention) {
  // Odd order: DC gain 1; even order: DC gain 10^(-rp/20) (peak 1 in the ripple), as scipy.
  for (int n : {3, 4}) {
    const Zpk z = ellip_prototype(n, kRp, kRs);
    std::complex<double> h = z.gain;
    for (const auto& q : z.zeros) h *= -q;
    for (const auto& p : z.poles) h /= -p;
    EXPECT_NEAR(std::abs(h), n % 2 ? 1.0 : std::pow(10.0, -kRp / 20.0), 1e-12) << n;
  }
}

TEST(IirDesign, LowpassHighpassBandstopAndButterworthShapes) {
  const Sos lp = design_ellip(4, 0.5, 40.0, {BandType::kLowpass, 20.0, 0.0}, 200.0);
  EXPECT_NEAR(gain_db(lp, 20.0, 200.0), -0.5, 1e-9);
  EXPECT_LT(gain_db(lp, 60.0, 200.0), -40.0 + 1e-9);
  const Sos hp = design_ellip(5, 1.0, 60.0, {BandType::kHighpass, 1.0, 0.0}, 200.0);
  EXPECT_NEAR(gain_db(hp, 1.0, 200.0), -1.0, 1e-9);
  EXPECT_LT(gain_db(hp, 0.01, 200.0), -60.0);
  const Sos bs = design_ellip(2, 1.0, 50.0, {BandType::kBandstop, 45.0, 55.0}, 200.0);
  EXPECT_LT(gain_db(bs, 50.0, 200.0), -50.0 + 1e-9);
  const Sos bw = design_butter(4, {BandType::kBandpass, 8.0, 24.0}, 200.0);
  EXPECT_NEAR(gain_db(bw, 8.0, 200.0), 20.0 * std::log10(std::sqrt(0.5)), 1e-9);
}

TEST(IirDesign, RejectsBadSpecifications) {
  EXPECT_THROW(design_ellip(3, 1.0, 60.0, {BandType::kBandpass, 30.0, 10.0}, 200.0),
               std::invalid_argument);
  EXPECT_THROW(design_ellip(3, 1.0, 60.0, {BandType::kBandpass, 0.1, 100.0}, 200.0),
               std::invalid_argument);
  EXPECT_THROW(design_ellip(0, 1.0, 60.0, {BandType::kLowpass, 10.0, 0.0}, 200.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace bcisim::dsp
