// Background measured on generated signal (issue 3): 1/f slope, spatial correlation, line noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/eeg_synth/eeg_test_support.hpp"

namespace bcisim::eeg {
namespace {

// Least-squares slope of log10 PSD against log10 f.
double fitted_slope(std::span<const double> x, double fs, double lo, double hi) {
  std::vector<double> freqs;
  for (double f = lo; f <= hi + 1e-9; f += 0.5) freqs.push_back(f);
  const auto psd = test::welch_psd(x, fs, static_cast<int>(2 * fs), freqs);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(freqs.size());
  for (std::size_t i = 0; i < freqs.size(); ++i) {
    const double a = std::log10(freqs[i]), b = std::log10(psd[i]);
    sx += a;
    sy += b;
    sxx += a * a;
    sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

class BackgroundSlope : public ::testing::TestWithParam<double> {};

TEST_P(BackgroundSlope, FittedOneOverFSlopeMatchesTheExponent) {
  const double beta = GetParam();
  SubjectProfile p = test::silent_profile();  // rhythms, line and sensor noise off
  p.background_rms_uv = 12.0;
  p.background_exponent = beta;
  for (std::int64_t fs : {200, 512}) {
    EegGenerator g(test::montage_of(test::kPaper1Channels), fs, p, {13, 0, 0}, test::no_blinks());
    const auto x = test::generate(g, 120 * fs);
    for (const char* ch : {"Cz", "O1"}) {
      const double slope = fitted_slope(test::row(x, g.montage().index_of(ch)), static_cast<double>(fs), 2.0, 40.0);
      std::printf("1/f background beta %.1f at %lld Hz, %s: fitted slope %.2f over 2-40 Hz\n", beta,
                  static_cast<long long>(fs), ch, slope);
      EXPECT_NEAR(-slope, beta, 0.2);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Exponents, BackgroundSlope, ::testing::Values(1.0, 1.6, 2.0));

TEST(Background, TypicalSubjectLevelsAndSpatialCorrelation) {
  const std::int64_t fs = 200;
  EegGenerator g(test::montage_of(test::kNineteenChannels), fs, SubjectProfile{}, {13, 1, 0}, test::no_blinks());
  const auto x = test::generate(g, 60 * fs);
  const auto& m = g.montage();
  auto corr = [&](const char* a, const char* b) {
    const auto u = test::bandpass(test::row(x, m.index_of(a)), 1.0, 40.0, fs);
    const auto v = test::bandpass(test::row(x, m.index_of(b)), 1.0, 40.0, fs);
    double su = 0, sv = 0, suv = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      su += u[i] * u[i];
      sv += v[i] * v[i];
      suv += u[i] * v[i];
    }
    return suv / std::sqrt(su * sv);
  };
  double rms_sum = 0.0;
  for (int c = 0; c < g.channels(); ++c) {
    const auto y = test::bandpass(test::row(x, c), 1.0, 40.0, fs);
    double s = 0;
    for (double v : y) s += v * v;
    rms_sum += std::sqrt(s / static_cast<double>(y.size()));
  }
  const double rms = rms_sum / g.channels();
  const double near = corr("C3", "P3"), far = corr("Fp1", "O2");
  std::printf("Typical subject: 1-40 Hz RMS %.1f uV (mean over 19 channels); corr C3-P3 %.2f, Fp1-O2 %.2f\n", rms, near,
              far);
  EXPECT_GT(rms, 8.0);   // tens of microvolts peak to peak
  EXPECT_LT(rms, 40.0);
  EXPECT_GT(near, far + 0.2);  // neighbours correlate through volume conduction
}

TEST(LineNoise, PeakAtTheConfiguredFrequency) {
  for (double line : {50.0, 60.0}) {
    const std::int64_t fs = 250;
    SubjectProfile p;
    p.line_noise_uv = 5.0;
    GeneratorOptions o = test::no_blinks();
    o.line_frequency_hz = line;
    EegGenerator g(test::montage_of(test::kPaper1Channels), fs, p, {17, 0, 0}, o);
    const auto x = test::generate(g, 30 * fs);
    const auto cz = test::row(x, g.montage().index_of("Cz"));
    const double other = line == 50.0 ? 60.0 : 50.0;
    const double s_line = test::snr_at(cz, fs, line, 4 * fs), s_other = test::snr_at(cz, fs, other, 4 * fs);
    const double s_h2 = test::snr_at(cz, fs, 2 * line, 4 * fs);
    std::printf("Line %.0f Hz: peak/neighbours at %.0f Hz %.0f, at %.0f Hz %.2f, at %.0f Hz %.0f\n", line, line, s_line,
                other, s_other, 2 * line, s_h2);
    EXPECT_GT(s_line, 10.0);
    EXPECT_LT(s_other, 2.0);
    EXPECT_GT(s_h2, 3.0);  // harmonic
  }
}

}  // namespace
}  // namespace bcisim::eeg
