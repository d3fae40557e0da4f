// Real-time factor of one meal cycle of Ha 2021 (Section 3.2): one subject eats one meal through
// the hybrid BCI, with real detectors (calibrated once, outside the timing) and with their oracle
// twins; the Caremeal's seven joints on CVODE motors and ODE arms. The counter "rtf" is simulated
// seconds per wall-clock second.
//
// The split: three benchmarks run each part alone on the loop's workload per simulated second:
// the seven-joint arm at 1 ms steps driven by the meal-cycle controller through a cycle's moves
// (physics), the EEG of five channels at 128 Hz generated in 1 s blocks and streamed through the
// three detectors' causal filters (EEG), and one decision per 1 s hop of one detector, the three
// in turn (detection).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/run/ha2021/meal_detectors.hpp"
#include "engine/run/ha2021/meal_experiment.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/scenario/scenario.hpp"
#include "models/arm/arm_factory.hpp"
#include "models/arm/caremeal.hpp"
#include "models/control/ha2021/meal_cycle_controller.hpp"

namespace {

using namespace bcisim;

scenario::Scenario meal_scenario(const char* file) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/" + file, {"subjects.count=1", "meal.meals=1"});
}
const scenario::Scenario& real_scenario() {
  static const scenario::Scenario sc = meal_scenario("ha2021_meal.yaml");
  return sc;
}
const run::ha2021::CalibratedMealDetectors& detectors() {
  static const run::ha2021::CalibratedMealDetectors d = run::ha2021::calibrate_meal_detectors(real_scenario(), 0);
  return d;
}

double simulated_seconds(const run::ExperimentOutput& out) {
  double end = 0.0;
  for (const auto& r : out.events.records()) end = std::max(end, r.time.seconds());
  return end;
}

void run_cycle(benchmark::State& state, const scenario::Scenario& sc) {
  double sim_s = 0.0;
  for (auto _ : state) {
    const auto out = run::ha2021::run_meal(sc);
    sim_s += simulated_seconds(out);
    benchmark::DoNotOptimize(out.trials_csv.data());
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_meal"] = sim_s / static_cast<double>(state.iterations());
}

// The loop with real detectors: the timing includes each run's calibration session (the
// experiment calibrates per subject); BM_MealDetection and BM_MealEeg give the online share.
void BM_MealCycleReal(benchmark::State& state) { run_cycle(state, real_scenario()); }
BENCHMARK(BM_MealCycleReal)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_MealCycleOracle(benchmark::State& state) {
  static const scenario::Scenario sc = meal_scenario("ha2021_meal_oracle.yaml");
  run_cycle(state, sc);
}
BENCHMARK(BM_MealCycleOracle)->Unit(benchmark::kMillisecond);

constexpr double kPartSeconds = 10.0;  // simulated seconds per iteration of the part benchmarks

// Arg 0: the shipped ramp (meal.voltage_hold: ramp); 1: the voltages held (zero_order).
void BM_MealPhysics(benchmark::State& state) {
  const auto& sc = real_scenario();
  const arm::VoltageHold hold = state.range(0) == 0 ? arm::VoltageHold::kRamp : arm::VoltageHold::kZeroOrder;
  arm::ArmOptions o = arm::caremeal::arm_options();
  o.communication_step_s = sc.plant.communication_step;
  std::string error;
  const auto params = control::ha2021::caremeal_cycle_params(o, sc.ha2021.meal.speed_fraction, control::ServoDesign{}, &error);
  double sim_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    auto arm = std::move(*arm::make_arm_plant(o).value);
    control::ha2021::MealCycleController controller(*params);
    controller.on_command(0.0, control::ha2021::TripleBlink{});
    controller.on_command(0.0, control::ha2021::FoodChosen{3});
    std::array<double, arm::caremeal::kJointCount> q{}, v{};
    state.ResumeTiming();
    const double h = sc.plant.communication_step;
    const int steps = static_cast<int>(kPartSeconds / h);
    for (int k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = arm->link_angle_rad(i);
      controller.control(k * h, q, v);
      arm->advance_to((k + 1) * h, v, hold);
    }
    benchmark::DoNotOptimize(controller.take_events());
    sim_s += kPartSeconds;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MealPhysics)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_MealEeg(benchmark::State& state) {
  const auto& sc = real_scenario();
  const auto profile = eeg::draw_subject(run::to_population_params(sc.subjects), sc.subjects.population_seed, 0);
  run::ha2021::MealDetectorBank bank(sc, &detectors());
  eeg::EegGenerator gen(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = 1, .subject = 0},
                        run::to_generator_options(sc.eeg));
  const auto block_n = static_cast<std::int64_t>(sc.ha2021.online.hop * static_cast<double>(sc.eeg.sampling_rate));
  Eigen::MatrixXd block(gen.channels(), block_n);
  double sim_s = 0.0;
  for (auto _ : state) {
    const int blocks = static_cast<int>(kPartSeconds / sc.ha2021.online.hop);
    for (int b = 0; b < blocks; ++b) {
      gen.generate(block_n, block);
      bank.push(block);
    }
    sim_s += kPartSeconds;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MealEeg)->Unit(benchmark::kMillisecond);

void BM_MealDetection(benchmark::State& state) {
  const auto& sc = real_scenario();
  run::ha2021::MealDetectorBank bank(sc, &detectors());
  const auto profile = eeg::draw_subject(run::to_population_params(sc.subjects), sc.subjects.population_seed, 0);
  eeg::EegGenerator gen(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile, eeg::GeneratorKey{.seed = 1, .subject = 0},
                        run::to_generator_options(sc.eeg));
  Eigen::MatrixXd block(gen.channels(), 5 * sc.eeg.sampling_rate);
  gen.generate(block.cols(), block);
  bank.push(block);
  auto rng = kernel::RandomStream::from_seed(3);
  double sim_s = 0.0;
  for (auto _ : state) {
    const int hops = static_cast<int>(kPartSeconds / sc.ha2021.online.hop);
    for (int h = 0; h < hops; ++h)
      benchmark::DoNotOptimize(bank.decide(static_cast<run::ha2021::MealDetector>(h % run::ha2021::kMealDetectorCount), 0, rng));
    sim_s += kPartSeconds;
  }
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MealDetection)->Unit(benchmark::kMillisecond);

}  // namespace
