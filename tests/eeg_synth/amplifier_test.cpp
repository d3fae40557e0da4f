// Amplifier ring buffer: wrap-around, windows across the wrap, out-of-range windows, channel
// selection, the optional gain/ADC model, and no heap allocation in append()/window().
#include "eeg_synth/amplifier.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

// ---- allocation counter ---------------------------------------------------------------------
// Eigen allocates with std::malloc, not operator new, so counting operator new alone would miss
// a hidden Eigen temporary. On glibc the program may interpose malloc/calloc/realloc; we forward
// to glibc's own entry points (same allocator, so free() stays valid) and count while armed.
// Not under AddressSanitizer, which owns malloc itself.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BCISIM_NO_MALLOC_HOOK 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BCISIM_NO_MALLOC_HOOK 1
#endif
#if defined(__GLIBC__) && !defined(BCISIM_NO_MALLOC_HOOK)
#define BCISIM_COUNT_MALLOC 1
namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_allocations{0};
}  // namespace
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  if (g_armed.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
}
#endif

namespace {

using bcisim::eeg::Amplifier;
using bcisim::eeg::AmplifierOptions;

const std::vector<std::string> kNames = {"O1", "Oz", "O2"};

// Sample k of channel c has the value 1000 c + k: every window's content is predictable.
Eigen::MatrixXd ramp_block(std::int64_t first, std::int64_t n, int channels = 3) {
  Eigen::MatrixXd b(channels, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index c = 0; c < channels; ++c) b(c, j) = 1000.0 * static_cast<double>(c) + static_cast<double>(first + j);
  return b;
}

void expect_ramp(const Eigen::MatrixXd& w, std::int64_t first) {
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index c = 0; c < w.rows(); ++c)
      ASSERT_EQ(w(c, j), 1000.0 * static_cast<double>(c) + static_cast<double>(first + j))
          << "channel " << c << " column " << j;
}

TEST(Amplifier, AppendsAndReadsWithoutWrap) {
  Amplifier amp(kNames, 200, 100);
  amp.append(ramp_block(0, 40));
  EXPECT_EQ(amp.total_samples(), 40);
  EXPECT_EQ(amp.oldest_sample(), 0);
  Eigen::MatrixXd w(3, 25);
  ASSERT_TRUE(amp.window(40, 25, w));
  expect_ramp(w, 15);
  expect_ramp(amp.latest(40), 0);
}

TEST(Amplifier, WrapsAroundAndServesWindowsAcrossTheWrap) {
  Amplifier amp(kNames, 200, 64);
  // Odd block sizes so that the blocks themselves straddle the wrap point in several places.
  std::int64_t k = 0;
  for (const std::int64_t n : {13, 29, 7, 31, 64, 5, 17}) {
    amp.append(ramp_block(k, n));
    k += n;
  }
  ASSERT_EQ(amp.total_samples(), k);  // 166
  EXPECT_EQ(amp.oldest_sample(), k - 64);
  Eigen::MatrixXd w(3, 50);
  // [116, 166) spans columns 52..63 then 0..37 of the ring.
  ASSERT_TRUE(amp.window(k, 50, w));
  expect_ramp(w, k - 50);
  // Every window of every length that is held is correct.
  for (std::int64_t len = 1; len <= 64; ++len) {
    Eigen::MatrixXd v(3, len);
    for (std::int64_t end = amp.oldest_sample() + len; end <= k; ++end) {
      ASSERT_TRUE(amp.window(end, len, v)) << end << " " << len;
      expect_ramp(v, end - len);
    }
  }
  expect_ramp(amp.latest(64), k - 64);
}

TEST(Amplifier, BlockLongerThanTheRingKeepsItsTail) {
  Amplifier amp(kNames, 200, 10);
  amp.append(ramp_block(0, 3));
  amp.append(ramp_block(3, 25));
  EXPECT_EQ(amp.total_samples(), 28);
  expect_ramp(amp.latest(10), 18);
}

TEST(Amplifier, WindowsNotYetOrNoLongerHeldReturnFalse) {
  Amplifier amp(kNames, 200, 32);
  amp.append(ramp_block(0, 100));
  Eigen::MatrixXd w = Eigen::MatrixXd::Constant(3, 16, -7.0);
  EXPECT_FALSE(amp.window(101, 16, w));  // not yet
  EXPECT_FALSE(amp.window(83, 16, w));   // starts at 67 < oldest 68
  EXPECT_TRUE((w.array() == -7.0).all()) << "out must stay untouched on failure";
  EXPECT_TRUE(amp.window(84, 16, w));
  expect_ramp(w, 68);
  EXPECT_TRUE(amp.window(100, 16, w));
  // Malformed requests, which can never succeed, throw.
  EXPECT_THROW(amp.window(100, 0, w), std::invalid_argument);
  Eigen::MatrixXd big(3, 33);
  EXPECT_THROW(amp.window(100, 33, big), std::invalid_argument);
  EXPECT_THROW(amp.window(10, 16, w), std::invalid_argument);  // before sample 0
  Eigen::MatrixXd wrong(2, 16);
  EXPECT_THROW(amp.window(100, 16, wrong), std::invalid_argument);
  EXPECT_THROW(amp.latest(33), std::out_of_range);
  EXPECT_THROW(amp.append(Eigen::MatrixXd::Zero(2, 4)), std::invalid_argument);
}

TEST(Amplifier, SelectsChannelsByName) {
  const std::vector<std::string> names = {"Fz", "C3", "Cz", "C4", "O1", "O2"};
  Amplifier amp(names, 250, 50);
  amp.append(ramp_block(0, 70, 6));
  const std::vector<std::string> want = {"O2", "O1"};
  const std::vector<int> idx = amp.channel_indices(want);
  ASSERT_EQ(idx, (std::vector<int>{5, 4}));
  Eigen::MatrixXd w(2, 30);
  ASSERT_TRUE(amp.window(65, 30, idx, w));  // crosses the wrap at 50
  for (Eigen::Index j = 0; j < 30; ++j) {
    EXPECT_EQ(w(0, j), 5000.0 + 35.0 + static_cast<double>(j));
    EXPECT_EQ(w(1, j), 4000.0 + 35.0 + static_cast<double>(j));
  }
  const std::vector<std::string> bad = {"O1", "Pz"};
  try {
    amp.channel_indices(bad);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Pz"), std::string::npos);
  }
  const std::vector<int> out_of_range = {6};
  Eigen::MatrixXd one(1, 30);
  EXPECT_THROW(amp.window(65, 30, out_of_range, one), std::invalid_argument);
}

TEST(Amplifier, SampleClockIsTheKernels) {
  Amplifier amp(kNames, 512, 16);
  EXPECT_EQ(amp.sample_time(512).ns(), 1'000'000'000);
  EXPECT_EQ(amp.sample_time(3).ns(), bcisim::kernel::sample_time(3, 512).ns());
  EXPECT_THROW(Amplifier(kNames, 200.5, 16), std::invalid_argument);
  EXPECT_THROW(Amplifier(kNames, 200, 0), std::invalid_argument);
  EXPECT_THROW(Amplifier({"O1", "O1"}, 200, 16), std::invalid_argument);
}

TEST(Amplifier, GainAndAdcResolution) {
  AmplifierOptions opt;
  opt.gain = 0.5;
  opt.lsb_uv = 0.25;
  Amplifier amp({"Cz"}, 200, 8, opt);
  Eigen::MatrixXd b(1, 4);
  b << 1.0, 1.3, -2.6, 10.1;  // x 0.5 = 0.5, 0.65, -1.3, 5.05 -> nearest multiple of 0.25
  amp.append(b);
  const Eigen::MatrixXd w = amp.latest(4);
  EXPECT_DOUBLE_EQ(w(0, 0), 0.5);
  EXPECT_DOUBLE_EQ(w(0, 1), 0.75);
  EXPECT_DOUBLE_EQ(w(0, 2), -1.25);
  EXPECT_DOUBLE_EQ(w(0, 3), 5.0);
  for (int j = 0; j < 4; ++j) EXPECT_LE(std::abs(w(0, j) - 0.5 * b(0, j)), 0.125 + 1e-12);
}

#ifdef BCISIM_COUNT_MALLOC
TEST(Amplifier, AppendAndWindowDoNotAllocate) {
  Amplifier amp({"Fz", "C3", "Cz", "C4", "O1", "O2"}, 200, 1000);
  AmplifierOptions quantised;
  quantised.lsb_uv = 0.1;
  quantised.gain = 1.01;
  Amplifier amp_q({"Fz", "C3", "Cz", "C4", "O1", "O2"}, 200, 1000, quantised);
  const Eigen::MatrixXd big = ramp_block(0, 400, 6);
  Eigen::MatrixXd out(6, 200);
  Eigen::MatrixXd out2(2, 200);
  const std::vector<int> idx = {4, 5};
  // Sanity check that the hook counts at all.
  g_allocations = 0;
  g_armed = true;
  { Eigen::MatrixXd probe(6, 10); probe.setZero(); }
  g_armed = false;
  ASSERT_GE(g_allocations.load(), 1) << "malloc hook is not active";

  g_allocations = 0;
  g_armed = true;
  bool ok = true;
  for (int i = 0; i < 50; ++i) {
    amp.append(big.middleCols(37 * (i % 5), 37));  // a block of a matrix: no Ref temporary
    amp_q.append(big.middleCols(11, 53));
    amp_q.append(big.leftCols(200));
    amp.append(big);
    ok = ok && amp.window(amp.total_samples(), 200, out);
    ok = ok && amp.window(amp.total_samples() - 3, 200, idx, out2);
    ok = ok && amp_q.window(amp_q.total_samples(), 200, out);
  }
  g_armed = false;
  EXPECT_TRUE(ok);
  EXPECT_EQ(g_allocations.load(), 0);
}
#endif

}  // namespace
