// Real-time factor of the closed loop of Rakshit 2020 (issue 5): one trial of one subject in
// which the person moves one link (link 2, against gravity) with the proposed scheme, real
// decoders (calibrated once, outside the timing, and cached), the ODE Jaco and the CVODE motors.
// The counter "rtf" is simulated seconds per wall-clock second.
//
// The split between physics, EEG and decoding is measured by three benchmarks that run each part
// alone on the same workload per simulated second as the loop: the arm with one driven joint and
// two braked (1 ms steps), the EEG of nine channels at 200 Hz generated in 0.1 s blocks and
// preprocessed by the three decoders' streaming chains, and one decision every 0.1 s hop of the
// decoder that the BCI listens to (SSVEP, MI or P300, taken in turn).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/run/rakshit2020/closed_loop_arm.hpp"
#include "engine/run/rakshit2020/closed_loop_experiment.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/scenario/scenario.hpp"

namespace {



using namespace bcisim;

const std::vector<scenario::rakshit2020::DecoderFamily> kFamilies{scenario::rakshit2020::DecoderFamily::kSsvep, scenario::rakshit2020::DecoderFamily::kMi,
                                                   scenario::rakshit2020::DecoderFamily::kP300};

const scenario::Scenario& loop_scenario() {
  static const scenario::Scenario sc = [] {
    const std::filesystem::path cache = std::filesystem::path(BCISIM_BINARY_DIR) / "bench_calibration_cache";
    ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
    return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed.yaml",
                                   {"subjects.count=1", "task.trials=1", "task.links=[\"2\"]"});
  }();
  return sc;
}

const run::CalibratedDecoders& decoders() {
  static const run::CalibratedDecoders d =
      run::calibrate_online_decoders(loop_scenario(), 0, kFamilies, run::default_calibration_cache());
  return d;
}

double simulated_seconds(const run::ExperimentOutput& out) {
  double end = 0.0;
  for (const auto& r : out.events.records()) end = std::max(end, r.time.seconds());
  return end;
}

// One closed-loop movement per iteration; the real-time factor over the simulated seconds.
void time_movements(benchmark::State& state, const scenario::Scenario& sc) {
  double sim_s = 0.0;
  for (auto _ : state) {
    const auto out = run::run_closed_loop(sc);
    sim_s += simulated_seconds(out);
    benchmark::DoNotOptimize(out.trials_csv.data());
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_trial"] = sim_s / static_cast<double>(state.iterations());
}

void BM_ClosedLoopMovement(benchmark::State& state) {
  (void)decoders();  // calibrates and fills the cache before the timing
  time_movements(state, loop_scenario());
}
BENCHMARK(BM_ClosedLoopMovement)->Unit(benchmark::kMillisecond);

// The same movement with the decoders' oracle twins at Table V's figures
// (rakshit2020_proposed_oracle.yaml): the loop without real decoding, the figure of the issue's
// 1000x aim.
void BM_ClosedLoopMovementOracle(benchmark::State& state) {
  static const scenario::Scenario sc = scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed_oracle.yaml",
                                                               {"subjects.count=1", "task.trials=1", "task.links=[\"2\"]"});
  time_movements(state, sc);
}
BENCHMARK(BM_ClosedLoopMovementOracle)->Unit(benchmark::kMillisecond);

constexpr double kPartSeconds = 10.0;  // simulated seconds per iteration of the part benchmarks

void BM_PhysicsOnly(benchmark::State& state) {
  auto sc = loop_scenario();
  double sim_s = 0.0;
  double cvode_steps = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto arm = run::make_closed_loop_arm(sc);
    arm->set_braked(0, true);
    arm->set_braked(2, true);
    const std::vector<double> v{0.0, 1.0, 0.0};
    state.ResumeTiming();
    const int steps = static_cast<int>(kPartSeconds / sc.plant.communication_step);
    for (int k = 1; k <= steps; ++k) arm->advance_to(k * sc.plant.communication_step, v);
    sim_s += kPartSeconds;
    cvode_steps += static_cast<double>(arm->motor_solver_stats(1).steps);
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["cvode_steps_per_sim_s"] = cvode_steps / sim_s;
}
BENCHMARK(BM_PhysicsOnly)->Unit(benchmark::kMillisecond);

void BM_EegOnly(benchmark::State& state) {
  const auto& sc = loop_scenario();
  const auto profile = eeg::draw_subject(eeg::PopulationParams{}, sc.subjects.population_seed, 0);
  run::OnlineDecoderBank bank(sc, kFamilies, &decoders());
  eeg::EegGenerator gen(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = 1, .subject = 0},
                        run::to_generator_options(sc.eeg));
  const auto block_n = static_cast<std::int64_t>(sc.rakshit2020.online.hop * static_cast<double>(sc.eeg.sampling_rate));
  Eigen::MatrixXd block(gen.channels(), block_n);
  double sim_s = 0.0;
  for (auto _ : state) {
    const int blocks = static_cast<int>(kPartSeconds / sc.rakshit2020.online.hop);
    for (int b = 0; b < blocks; ++b) {
      gen.generate(block_n, block);
      bank.push(block);
    }
    sim_s += kPartSeconds;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EegOnly)->Unit(benchmark::kMillisecond);

void BM_DecodingOnly(benchmark::State& state) {
  const auto& sc = loop_scenario();
  run::OnlineDecoderBank bank(sc, kFamilies, &decoders());
  // Fill the windows with simulated EEG once; the cost of a decision does not depend on it.
  const auto profile = eeg::draw_subject(eeg::PopulationParams{}, sc.subjects.population_seed, 0);
  eeg::EegGenerator gen(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = 1, .subject = 0},
                        run::to_generator_options(sc.eeg));
  Eigen::MatrixXd block(gen.channels(), 2 * sc.eeg.sampling_rate);
  gen.generate(block.cols(), block);
  bank.push(block);
  auto rng = kernel::RandomStream::from_seed(3);
  const std::vector<scenario::rakshit2020::DecoderFamily>& families = kFamilies;
  double sim_s = 0.0;
  for (auto _ : state) {
    const int hops = static_cast<int>(kPartSeconds / sc.rakshit2020.online.hop);
    for (int h = 0; h < hops; ++h) benchmark::DoNotOptimize(bank.decide(families[static_cast<std::size_t>(h % 3)], 0, rng));
    sim_s += kPartSeconds;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodingOnly)->Unit(benchmark::kMillisecond);

}  // namespace
