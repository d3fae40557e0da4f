// Paper 3's costs (issue 14): one decision of the six-class decoder (features of a 125-sample
// window on C3 and C4 plus the two-level one-versus-rest tree), one planned segment for each
// optimiser of Table 4 (the objective is eq. (7)'s integral by adaptive Simpson), and one run of
// the online loop (scenarios/bhattacharyya_online*.yaml) with its real-time factor "rtf"
// (simulated seconds per wall-clock second): the oracle twin, and the real decoder with the EEG
// (calibrated once, outside the timing; its runs cut to online.max_duration 20 s, the rate being
// per simulated second).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "engine/kernel/event_log.hpp"
#include "engine/kernel/random.hpp"
#include "engine/run/bhattacharyya/decoder_options.hpp"
#include "engine/run/bhattacharyya/online_experiment.hpp"
#include "engine/run/bhattacharyya/planner_options.hpp"
#include "engine/scenario/bhattacharyya/bhattacharyya_config.hpp"
#include "engine/scenario/scenario.hpp"
#include "models/control/bhattacharyya/energy_trajectory_planner.hpp"
#include "models/decoders/bhattacharyya/mi_tree_decoder.hpp"

namespace {

using namespace bcisim;
namespace dec = decoders::bhattacharyya;

// A calibrated tree on seeded noise windows (the cost does not depend on what the classes mean).
dec::MiTreeDecoder calibrated(const std::string& classifier) {
  const scenario::bhattacharyya::DecoderConfig config;
  dec::MiTreeDecoder decoder(run::bhattacharyya::to_tree_options(config, classifier), run::bhattacharyya::node_factory(config, classifier));
  kernel::RandomStream rng = kernel::RandomStream::from_seed(5);
  std::vector<decoders::Epoch> epochs;
  for (int i = 0; i < 210; ++i) {
    decoders::Epoch e;
    e.data.resize(2, 125);
    for (Eigen::Index c = 0; c < 2; ++c) {
      for (Eigen::Index k = 0; k < 125; ++k) e.data(c, k) = rng.normal(0.0, 10.0);
    }
    e.label = i % 7;
    epochs.push_back(e);
  }
  decoder.calibrate(epochs, rng);
  return decoder;
}

void BM_Bhattacharyya_Decode(benchmark::State& state, const std::string& classifier) {
  const dec::MiTreeDecoder decoder = calibrated(classifier);
  kernel::RandomStream rng = kernel::RandomStream::from_seed(9);
  Eigen::MatrixXd window(2, 125);
  for (Eigen::Index c = 0; c < 2; ++c) {
    for (Eigen::Index k = 0; k < 125; ++k) window(c, k) = rng.normal(0.0, 10.0);
  }
  for (auto _ : state) benchmark::DoNotOptimize(decoder.decode(window));
}
BENCHMARK_CAPTURE(BM_Bhattacharyya_Decode, nb, std::string("gaussian_nb"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_Decode, svm, std::string("svc_linear"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_Decode, rsvm, std::string("svc"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_Decode, knn, std::string("knn"))->Unit(benchmark::kMicrosecond);

// One segment of Fig. 5's path, (20, 25) -> (20, 35) deg in 0.5 s from rest, at the shipped
// scenario's settings.
void BM_Bhattacharyya_PlanSegment(benchmark::State& state, const std::string& optimizer) {
  const scenario::bhattacharyya::PlannerConfig config;
  const auto geometry = run::bhattacharyya::to_arm_geometry(config.arm);
  const auto options = run::bhattacharyya::to_planner_options(config);
  const std::vector<control::bhattacharyya::ArmPose> via{control::bhattacharyya::ArmPose::from_deg(20, 25),
                                                         control::bhattacharyya::ArmPose::from_deg(20, 35)};
  std::int64_t evaluations = 0, segments = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    kernel::RandomStream rng = kernel::RandomStream::from_seed(++seed);
    const auto plan = control::bhattacharyya::plan_energy_trajectory(geometry, via, options,
                                                                     run::bhattacharyya::segment_optimizer(config, optimizer, rng));
    evaluations += plan.total_objective_evaluations;
    ++segments;
    benchmark::DoNotOptimize(plan.total_energy_integral_J_s);
  }
  state.counters["evaluations_per_segment"] = static_cast<double>(evaluations) / static_cast<double>(segments);
}
BENCHMARK_CAPTURE(BM_Bhattacharyya_PlanSegment, de, std::string("de"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_PlanSegment, de_conventional, std::string("de_conventional"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_PlanSegment, pso, std::string("pso"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_PlanSegment, iwo, std::string("iwo"))->Unit(benchmark::kMillisecond);

// One online run (subject 0), a new run index each iteration (a new target and new draws).
void BM_Bhattacharyya_OnlineRun(benchmark::State& state, const std::string& file) {
  static const scenario::Scenario oracle_sc = scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/bhattacharyya_online_oracle.yaml");
  static const scenario::Scenario real_sc =
      scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/bhattacharyya_online.yaml", {"online.max_duration=20"});
  const scenario::Scenario& sc = file == "oracle" ? oracle_sc : real_sc;
  const auto decoder = run::bhattacharyya::calibrate_online_decoder(sc, 0);
  double sim_s = 0.0, decisions = 0.0;
  int run = 0;
  for (auto _ : state) {
    kernel::EventLog log;
    const auto r = run::bhattacharyya::simulate_online_run(sc, 0, run++, decoder ? &*decoder : nullptr, log);
    sim_s += r.simulated_s;
    decisions += r.decisions;
    benchmark::DoNotOptimize(r.energy_j_s);
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_run"] = sim_s / static_cast<double>(state.iterations());
  state.counters["s_per_decision"] = benchmark::Counter(decisions, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_Bhattacharyya_OnlineRun, oracle, std::string("oracle"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Bhattacharyya_OnlineRun, real_decoder, std::string("real"))->Unit(benchmark::kMillisecond);

}  // namespace
