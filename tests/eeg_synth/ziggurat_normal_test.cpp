#include "eeg_synth/ziggurat_normal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bcisim::eeg {
namespace {

// Moments and tail mass of 2e6 draws against N(0, 1); the standard errors are about 7e-4 (mean),
// 1e-3 (variance) and 4e-5 (P(|x| > 3) = 0.0026998).
TEST(ZigguratNormal, MomentsAndTailsOfTheStandardNormal) {
  kernel::RandomStream rng({1, 2, 3, "test/ziggurat"});
  const int n = 2'000'000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond3 = 0, below_m1 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = ZigguratNormal::draw(rng);
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    beyond3 += std::abs(x) > 3.0 ? 1 : 0;
    below_m1 += x < -1.0 ? 1 : 0;
  }
  EXPECT_NEAR(s1 / n, 0.0, 4e-3);
  EXPECT_NEAR(s2 / n, 1.0, 5e-3);
  EXPECT_NEAR(s4 / n, 3.0, 3e-2);
  EXPECT_NEAR(static_cast<double>(beyond3) / n, 0.0026998, 2.5e-4);
  EXPECT_NEAR(static_cast<double>(below_m1) / n, 0.158655, 1.5e-3);
}

TEST(ZigguratNormal, SameStreamSameDraws) {
  kernel::RandomStream a({9, 0, 0, "x"}), b({9, 0, 0, "x"});
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(ZigguratNormal::draw(a), ZigguratNormal::draw(b));
}

}  // namespace
}  // namespace bcisim::eeg
