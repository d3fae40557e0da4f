// Amplifier ring buffer throughput: append of generator blocks and decoder windows, in
// channel-samples per second (items/s). Speed is measured here, never asserted (DESIGN.md,
// "Testing"). Typical load for reference: 19 channels at 512 Hz is ~10^4 channel-samples per
// simulated second, so anything above ~10^8/s leaves the amplifier invisible in a run.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "eeg_synth/amplifier.hpp"

namespace {

using bcisim::eeg::Amplifier;
using bcisim::eeg::AmplifierOptions;

std::vector<std::string> names(int n) {
  std::vector<std::string> v;
  for (int i = 0; i < n; ++i) v.push_back("ch" + std::to_string(i));
  return v;
}

// Args: channels, block length in samples. Ring of 10 s at 512 Hz; block sizes that do not
// divide the ring, so appends regularly straddle the wrap.
void BM_AmplifierAppend(benchmark::State& state) {
  const int channels = static_cast<int>(state.range(0));
  const auto block_len = static_cast<Eigen::Index>(state.range(1));
  Amplifier amp(names(channels), 512, 5120);
  const Eigen::MatrixXd block = Eigen::MatrixXd::Random(channels, block_len);
  for (auto _ : state) {
    amp.append(block);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * channels * block_len);
}
BENCHMARK(BM_AmplifierAppend)->Args({19, 37})->Args({19, 512})->Args({64, 512});

void BM_AmplifierAppendQuantised(benchmark::State& state) {
  const int channels = static_cast<int>(state.range(0));
  const auto block_len = static_cast<Eigen::Index>(state.range(1));
  AmplifierOptions opt;
  opt.gain = 1.01;
  opt.lsb_uv = 0.1;
  Amplifier amp(names(channels), 512, 5120, opt);
  const Eigen::MatrixXd block = Eigen::MatrixXd::Random(channels, block_len) * 50.0;
  for (auto _ : state) {
    amp.append(block);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * channels * block_len);
}
BENCHMARK(BM_AmplifierAppendQuantised)->Args({19, 512});

// Args: channels, window length. The window end advances by a hop of 97 samples so windows sit
// anywhere in the ring, including across the wrap.
void BM_AmplifierWindow(benchmark::State& state) {
  const int channels = static_cast<int>(state.range(0));
  const auto length = static_cast<std::int64_t>(state.range(1));
  Amplifier amp(names(channels), 512, 5120);
  amp.append(Eigen::MatrixXd::Random(channels, 5120 + 1234));
  Eigen::MatrixXd out(channels, length);
  const std::int64_t lo = amp.oldest_sample() + length;
  const std::int64_t span = amp.total_samples() - lo + 1;
  std::int64_t step = 0;
  for (auto _ : state) {
    const std::int64_t end = lo + (step * 97) % span;
    ++step;
    benchmark::DoNotOptimize(amp.window(end, length, out));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * channels * length);
}
BENCHMARK(BM_AmplifierWindow)->Args({19, 512})->Args({19, 2048});

// Decoder reading a subset (O1, Oz, O2 of 19 channels, 4 s at 512 Hz: paper 2's SSVEP window).
void BM_AmplifierWindowSubset(benchmark::State& state) {
  Amplifier amp(names(19), 512, 5120);
  amp.append(Eigen::MatrixXd::Random(19, 5120 + 1234));
  const std::vector<int> idx = {16, 18, 17};
  const std::int64_t length = 2048;
  Eigen::MatrixXd out(3, length);
  const std::int64_t lo = amp.oldest_sample() + length;
  const std::int64_t span = amp.total_samples() - lo + 1;
  std::int64_t step = 0;
  for (auto _ : state) {
    const std::int64_t end = lo + (step * 97) % span;
    ++step;
    benchmark::DoNotOptimize(amp.window(end, length, idx, out));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 3 * length);
}
BENCHMARK(BM_AmplifierWindowSubset);

}  // namespace
