// EEG synthesis throughput (issue 3): channel-samples per second with every source active -
// background, alpha, mu/beta with an ongoing ERD, SSVEP, repeated P300/ErrP, blinks (deliberate
// and spontaneous), chewing EMG, line and sensor noise. Paper 1's nine channels at 200 Hz and a
// 19-channel montage at 512 Hz; generated in 0.1 s blocks (a typical amplifier block).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "eeg_synth/eeg_generator.hpp"

using namespace bcisim;
using namespace bcisim::eeg;

namespace {

const std::vector<std::string> kNine = {"Fz", "C3", "C4", "Cz", "P3", "P4", "Pz", "O1", "O2"};
const std::vector<std::string> kNineteen = {"Fp1", "Fp2", "F7", "F3", "Fz", "F4", "F8", "T7", "C3", "Cz",
                                            "C4",  "T8",  "P7", "P3", "Pz", "P4", "P8", "O1", "O2"};

void all_sources_for(EegGenerator& g, double seconds) {
  using kernel::Time;
  g.start_gaze(7.0, Time{});
  g.start_chewing(Time{});
  g.start_motor_imagery(MotorImagery::kRightHand, Time{});
  for (int i = 0; i < static_cast<int>(seconds); ++i) {
    (void)g.emit_erp(i % 2 == 0 ? ErpKind::kP300 : ErpKind::kErrP, Time::from_ms(1000 * i + 100));
    if (i % 3 == 0) (void)g.triple_blink(Time::from_ms(1000 * i + 400), 0.4);
  }
}

void run(benchmark::State& state, const std::vector<std::string>& channels, std::int64_t fs) {
  const Montage montage = make_montage(channels);
  const double seconds = 60.0;
  const auto total = static_cast<std::int64_t>(seconds * static_cast<double>(fs));
  const std::int64_t block = fs / 10;
  Eigen::MatrixXd out(static_cast<Eigen::Index>(channels.size()), block);
  std::int64_t channel_samples = 0;
  for (auto _ : state) {
    state.PauseTiming();
    EegGenerator g(montage, fs, SubjectProfile{}, {1, 0, 0});
    all_sources_for(g, seconds);
    state.ResumeTiming();
    for (std::int64_t done = 0; done < total; done += block) {
      g.generate(block, out);
      benchmark::DoNotOptimize(out.data());
    }
    channel_samples += total * static_cast<std::int64_t>(channels.size());
  }
  state.counters["channel_samples_per_s"] =
      benchmark::Counter(static_cast<double>(channel_samples), benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(channel_samples) / static_cast<double>(channels.size() * fs),
                         benchmark::Counter::kIsRate);
}

void BM_Eeg9ch200Hz(benchmark::State& state) { run(state, kNine, 200); }
void BM_Eeg19ch512Hz(benchmark::State& state) { run(state, kNineteen, 512); }

}  // namespace

BENCHMARK(BM_Eeg9ch200Hz)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Eeg19ch512Hz)->Unit(benchmark::kMillisecond);
