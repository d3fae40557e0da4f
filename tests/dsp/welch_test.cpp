#include "models/dsp/welch.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

TEST(Welch, WhiteNoiseDensityAndToneBandPower) {
  const double fs = 200.0;
  const Eigen::VectorXd noise = testing::white_noise(200000, 3, 2.0);
  const Spectrum sp = welch(noise, fs);
  ASSERT_EQ(sp.freqs_hz.size(), 129u);
  EXPECT_DOUBLE_EQ(sp.freqs_hz[128], 100.0);
  // One-sided density of white noise with variance 4: 4 / (fs / 2) = 0.04 per Hz.
  double mean = 0.0;
  for (std::size_t k = 1; k < 128; ++k) mean += sp.psd[k] / 127.0;
  EXPECT_NEAR(mean, 0.04, 0.002);

  Eigen::VectorXd tone(2000);
  for (Eigen::Index i = 0; i < tone.size(); ++i) tone(i) = 3.0 * std::sin(2.0 * std::numbers::pi * 12.5 * i / fs);
  // Power of A sin = A^2 / 2 = 4.5, collected over the Hann main lobe.
  EXPECT_NEAR(band_power(welch(tone, fs), 10.0, 15.0), 4.5, 0.05);
}

}  // namespace
}  // namespace bcisim::dsp
