#include <gtest/gtest.h>

#include "engine/kernel/time.hpp"

using bcisim::kernel::periodic_time;
using bcisim::kernel::sample_time;
using bcisim::kernel::Time;

TEST(Time, SampleTimesAreExactForTheRatesBcisimUses) {
  // 1e9 / fs is an integer for each of these rates, so sample k is at exactly k * (1e9 / fs) ns.
  for (std::int64_t fs : {128, 200, 250, 256, 512, 1000}) {
    const std::int64_t step = 1'000'000'000 / fs;
    for (std::int64_t k : {0LL, 1LL, 7LL, 12345LL, 86'400'000LL}) {
      EXPECT_EQ(sample_time(k, fs).ns(), k * step) << "fs=" << fs << " k=" << k;
    }
  }
}

TEST(Time, SampleTimeOfAnOddRateIsFloorOfExactValue) {
  // 300 Hz: 1e9/300 = 3333333.33.. ns; sample 1 is at 3333333 ns, sample 300 exactly at 1 s.
  EXPECT_EQ(sample_time(1, 300).ns(), 3'333'333);
  EXPECT_EQ(sample_time(300, 300).ns(), 1'000'000'000);
  EXPECT_EQ(sample_time(301, 300).ns(), 1'003'333'333);
}

TEST(Time, SampleTimeDoesNotOverflowForLongRecordings) {
  // A year at 1000 Hz: k * 1e9 would overflow int64 if computed naively (3.15e10 * 1e9).
  const std::int64_t k = 31'536'000'000LL;
  EXPECT_EQ(sample_time(k, 1000).ns(), k * 1'000'000);
}

TEST(Time, SecondsRoundToNearestNanosecond) {
  EXPECT_EQ(Time::from_seconds_rounded(0.001).ns(), 1'000'000);
  EXPECT_EQ(Time::from_seconds_rounded(0.1).ns(), 100'000'000);
  EXPECT_EQ(Time::from_seconds_rounded(1e-10).ns(), 0);
  EXPECT_EQ(Time::from_seconds_rounded(-2.5e-9).ns(), -2);  // nearbyint: ties to even
  EXPECT_THROW(Time::from_seconds_rounded(1e300), std::out_of_range);
  EXPECT_THROW(Time::from_seconds_rounded(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Time, PeriodicTimeIsOffsetPlusNPeriods) {
  const Time offset = Time::from_us(250);
  const Time period = Time::from_ms(1);
  EXPECT_EQ(periodic_time(offset, period, 0), offset);
  EXPECT_EQ(periodic_time(offset, period, 10'000'000).ns(), 250'000 + 10'000'000LL * 1'000'000LL);
}

TEST(Time, ArithmeticAndOrdering) {
  const Time a = Time::from_ms(3);
  const Time b = Time::from_us(2500);
  EXPECT_LT(b, a);
  EXPECT_EQ((a - b).ns(), 500'000);
  EXPECT_EQ((a + b).ns(), 5'500'000);
  EXPECT_DOUBLE_EQ(a.seconds(), 0.003);
}
