#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "engine/kernel/random.hpp"

using bcisim::kernel::RandomStream;
using bcisim::kernel::StreamKey;

namespace {
struct Moments {
  double mean = 0, var = 0;
};
template <class Draw>
Moments moments(int n, Draw draw) {
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    s += x;
    s2 += x * x;
  }
  Moments m;
  m.mean = s / n;
  m.var = s2 / n - m.mean * m.mean;
  return m;
}
}  // namespace

TEST(Random, XoshiroMatchesReferenceOutputs) {
  // Reference xoshiro256** 1.0 from state {1, 2, 3, 4}: the first outputs of Vigna's C code.
  auto r = RandomStream::from_state({1, 2, 3, 4});
  EXPECT_EQ(r.next_u64(), 11520ULL);
  EXPECT_EQ(r.next_u64(), 0ULL);
  EXPECT_EQ(r.next_u64(), 1509978240ULL);
  EXPECT_EQ(r.next_u64(), 1215971899390074240ULL);
}

TEST(Random, SplitMix64MatchesReferenceOutputs) {
  std::uint64_t state = 0;
  EXPECT_EQ(bcisim::kernel::splitmix64(state), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(bcisim::kernel::splitmix64(state), 0x6E789E6AA1B965F4ULL);
}

TEST(Random, GoldenFirstValuesForAKnownSeed) {
  // Pins the whole derivation (key hash -> SplitMix64 -> xoshiro256**): if any of it changes,
  // every stored result of every user changes, so this must fail loudly.
  RandomStream r(StreamKey{.seed = 42, .subject = 3, .trial = 7, .path = "eeg/background"});
  const std::uint64_t golden_hash = bcisim::kernel::hash_stream_key({.seed = 42, .subject = 3, .trial = 7, .path = "eeg/background"});
  EXPECT_EQ(golden_hash, 0x2491F47A6643AEB9ULL) << std::hex << "hash 0x" << golden_hash;
  const std::uint64_t a = r.next_u64();
  const std::uint64_t b = r.next_u64();
  EXPECT_EQ(a, 0x2E05E0D8BCA37170ULL) << "first 0x" << std::hex << a;
  EXPECT_EQ(b, 0xA2242116F1282C58ULL) << "second 0x" << std::hex << b;
}

TEST(Random, StreamsAreIndependentOfCreationOrder) {
  const StreamKey ka{.seed = 7, .subject = 1, .trial = 2, .path = "subject/perception"};
  const StreamKey kb{.seed = 7, .subject = 1, .trial = 2, .path = "eeg/p300"};
  RandomStream a1(ka);
  std::vector<std::uint64_t> a_first;
  for (int i = 0; i < 8; ++i) a_first.push_back(a1.next_u64());
  // Now create b first, draw from it, then a: a's numbers must not move.
  RandomStream b(kb);
  for (int i = 0; i < 1000; ++i) b.next_u64();
  RandomStream a2(ka);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a2.next_u64(), a_first[i]);
}

TEST(Random, DistinctKeysGiveDistinctStreams) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t subject : {StreamKey::kNone, std::uint64_t{0}, std::uint64_t{1}}) {
    for (std::uint64_t trial : {StreamKey::kNone, std::uint64_t{0}, std::uint64_t{1}}) {
      for (const char* path : {"", "a", "b", "eeg/background"}) {
        RandomStream r(StreamKey{.seed = 1, .subject = subject, .trial = trial, .path = path});
        firsts.insert(r.next_u64());
      }
    }
  }
  EXPECT_EQ(firsts.size(), 3u * 3u * 4u);
  // Swapping subject and trial must not collide.
  RandomStream x(StreamKey{.seed = 1, .subject = 1, .trial = StreamKey::kNone, .path = "p"});
  RandomStream y(StreamKey{.seed = 1, .subject = StreamKey::kNone, .trial = 1, .path = "p"});
  const std::uint64_t first_x = x.next_u64();
  const std::uint64_t first_y = y.next_u64();
  EXPECT_NE(first_x, first_y);
}

TEST(Random, UniformIsOnUnitIntervalWithRightMoments) {
  auto r = RandomStream::from_seed(1);
  double lo = 1, hi = 0;
  const auto m = moments(1'000'000, [&] {
    const double u = r.uniform01();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    return u;
  });
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(m.mean, 0.5, 0.002);
  EXPECT_NEAR(m.var, 1.0 / 12.0, 0.001);
}

TEST(Random, UniformIndexIsUnbiased) {
  auto r = RandomStream::from_seed(2);
  const int kBins = 7, kDraws = 700'000;
  std::vector<int> counts(kBins, 0);
  for (int i = 0; i < kDraws; ++i) ++counts[r.uniform_index(kBins)];
  double chi2 = 0;
  const double expected = static_cast<double>(kDraws) / kBins;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi2, 22.46);  // chi-square critical value, 6 dof, p = 0.001
}

TEST(Random, NormalHasRightMomentsAndTails) {
  auto r = RandomStream::from_seed(3);
  int beyond_2sd = 0;
  const int n = 1'000'000;
  const auto m = moments(n, [&] {
    const double x = r.normal(10.0, 2.0);
    if (std::fabs(x - 10.0) > 4.0) ++beyond_2sd;
    return x;
  });
  EXPECT_NEAR(m.mean, 10.0, 0.01);
  EXPECT_NEAR(m.var, 4.0, 0.02);
  EXPECT_NEAR(static_cast<double>(beyond_2sd) / n, 0.0455, 0.002);  // P(|Z| > 2)
}

TEST(Random, ExponentialHasRightMoments) {
  auto r = RandomStream::from_seed(4);
  const auto m = moments(1'000'000, [&] { return r.exponential(2.0); });
  EXPECT_NEAR(m.mean, 0.5, 0.002);
  EXPECT_NEAR(m.var, 0.25, 0.003);
}

TEST(Random, PoissonHasRightMomentsInBothRegimes) {
  auto r = RandomStream::from_seed(5);
  for (double mean : {0.3, 4.0, 9.9, 10.0, 37.5, 1000.0}) {
    const auto m = moments(400'000, [&] { return static_cast<double>(r.poisson(mean)); });
    EXPECT_NEAR(m.mean, mean, 0.01 * mean + 0.01) << "mean " << mean;
    EXPECT_NEAR(m.var, mean, 0.03 * mean + 0.01) << "mean " << mean;
  }
  // P(X = 0) for mean 4 is e^-4.
  int zeros = 0;
  for (int i = 0; i < 400'000; ++i) zeros += r.poisson(4.0) == 0;
  EXPECT_NEAR(zeros / 400'000.0, std::exp(-4.0), 0.002);
}
