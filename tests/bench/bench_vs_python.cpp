// bcisim against the Python stack a BCI researcher would use instead (issue 16, "Side by side
// with what a user would use instead"). This is the C++ half; scripts/bench_vs_python.py is the
// Python half and scripts/bench_vs_python runs both on the same machine in one run and prints
// the ratios. Each benchmark below times the same workload as one piece of the Python half:
//
//  1. BM_VsPy_EegGeneration: 60 s of EEG on the nine electrodes of
//     scenarios/rakshit2020_proposed.yaml (Fz C3 C4 Cz P3 P4 Pz O1 O2, standard 10-20 positions)
//     at 200 Hz with the scenario's generator options (linked ears, 50 Hz mains, the 0.3 s
//     amplifier high-pass), every source active as in bench_eeg.cpp: 36 source time courses
//     through the spherical head's lead field (12 1/f background dipoles, 2 alpha, 8 mu, 8 beta,
//     SSVEP, P300, ErrP, blink, 2 chewing EMG) plus line interference and sensor noise, in
//     0.1 s blocks. Python: mne.simulation.simulate_raw of 36 fixed dipoles of a discrete source
//     space in mne.make_sphere_model's sphere, + mne.simulation.add_noise, the time courses made
//     with numpy/scipy; once in one 60 s call, once in 0.1 s chunks, and once with the same lead
//     field applied by numpy per 0.1 s chunk instead of MNE's calls. The lead field / generator
//     set-up is outside the timing on both sides.
//     Counter: channel_samples_per_s (channels x samples generated per wall-clock second).
//  2. BM_VsPy_DcMotorProfile: the DC motor of eq. (18) with Table I's parameters
//     (models/plant/dc_motor_params.hpp) and the scenario's plant solver tolerances (rtol 1e-8,
//     atol 1e-10; 1e-12 on the four energy-ledger states, DcMotor's default), driven for 10 s by
//     eq. (11)'s V = s v0 exp(-lambda t) with the scenario's v0 = 4 V, lambda = 0.5 /s,
//     epsilon = 0.1 V (V = 0 once the envelope is below epsilon), s reversed at t = 2, 4 and 6 s,
//     held per 10 ms control tick and integrated piecewise, one advance_to() per tick (a
//     CVodeReInit at every tick, since V changes). Python: scipy.integrate.solve_ivp per tick
//     (LSODA and BDF, the same 7 states, tolerances and analytic Jacobian). Counter: sim_s_per_s
//     (simulated seconds per wall-clock second); the label carries the final rotor angle, which
//     the driver compares with Python's.
//  3. BM_VsPy_MiCspLdaDecision, BM_VsPy_P300WaveformLdaDecision: one decision on one 1 s window
//     of the nine channels at 200 Hz, preprocessing included: CAR over the nine, the decoder's
//     channels, its 6th-order elliptic band-pass run causally over the window from rest, then
//     decode(). MI: the CSP + LDA reference of the decoder catalogue (engine/run/decoding/
//     decoder_catalog.cpp, key "csp": C3 C4 Cz P3 P4 Pz, 8-24 Hz, two stages - MI present, then
//     left/right - each with 2 CSP pairs of log-power features, StandardScaler and LDA); P300: the
//     ERP waveform + shrinkage LDA reference (key "waveform": Fz Cz Pz, 0.1-10 Hz, 50 ms block
//     means, StandardScaler, Ledoit-Wolf LDA). Both calibrated once on synthetic epochs (the cost
//     of a decision does not depend on what was learnt). Python: scipy.signal.sosfilt +
//     mne.decoding.CSP + sklearn StandardScaler / LinearDiscriminantAnalysis, the same steps.
//     Counter: decisions_per_s.
//  4. BM_VsPy_ClosedLoopMotorOnly: run::run_closed_loop on scenarios/rakshit2020_proposed.yaml,
//     one subject, one trial, link 2, `arm.kind=none` (the CVODE motors alone, as the Python loop)
//     and `online.source=reference` (CCA + LDA, CSP + LDA, ERP waveform + shrinkage LDA: the
//     decoders the Python loop has), with `controller.voltage_output=sampled`: eq. (11) held per
//     10 ms tick, as the Python loop integrates it (bcisim's default hands the motor eq. (11) as
//     its function, which is cheaper; not the same work). Python: the same loop written once with the pieces above
//     (EEG chunk per 0.1 s hop through simulate_raw + add_noise, a decision per hop, the motor by
//     solve_ivp per 10 ms; again with the numpy EEG). BM_VsPy_ClosedLoopOdeArm is the same loop on the ODE Jaco (the
//     scenario's arm), which the Python loop does not have: more work on bcisim's side. Calibration
//     is outside the timing (cached on disk, read back inside run_closed_loop as in
//     bench_closed_loop.cpp). Counter: rtf (simulated seconds per wall-clock second).
//
// Single-threaded: bcisim is, and the driver runs Python with one BLAS / OpenMP thread. Every
// rate is per wall-clock second (UseRealTime), as Python's time.perf_counter measures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/random.hpp"
#include "engine/run/decoding/decoder_catalog.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/rakshit2020/closed_loop_experiment.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/scenario/scenario.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/dsp/common_average_reference.hpp"
#include "models/dsp/sos_filter.hpp"
#include "models/plant/dc_motor.hpp"

namespace {

using namespace bcisim;
using Family = scenario::rakshit2020::DecoderFamily;

const std::string kScenario = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed.yaml";

// The proposed scheme, one subject, one trial, link 2 (as bench_closed_loop.cpp), plus `extra`.
scenario::Scenario load_proposed(std::vector<std::string> extra) {
  const std::filesystem::path cache = std::filesystem::path(BCISIM_BINARY_DIR) / "bench_calibration_cache";
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  std::vector<std::string> overrides{"subjects.count=1", "task.trials=1", "task.links=[\"2\"]"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  return scenario::load_scenario(kScenario, overrides);
}

const scenario::Scenario& proposed() {
  static const scenario::Scenario sc = load_proposed({});
  return sc;
}

// ---- 1. EEG generation --------------------------------------------------------------------

constexpr double kEegSeconds = 60.0;

// Every source on, as bench_eeg.cpp (and the Python half's schedule): gaze at 7 Hz, chewing,
// right-hand imagery from t = 0, a P300 or an ErrP every second, a triple blink every 3 s, and
// the spontaneous blinks the generator draws.
void all_sources(eeg::EegGenerator& g, double seconds) {
  using kernel::Time;
  g.start_gaze(7.0, Time{});
  g.start_chewing(Time{});
  g.start_motor_imagery(eeg::MotorImagery::kRightHand, Time{});
  for (int i = 0; i < static_cast<int>(seconds); ++i) {
    (void)g.emit_erp(i % 2 == 0 ? eeg::ErpKind::kP300 : eeg::ErpKind::kErrP, Time::from_ms(1000 * i + 100));
    if (i % 3 == 0) (void)g.triple_blink(Time::from_ms(1000 * i + 400), 0.4);
  }
}

void BM_VsPy_EegGeneration(benchmark::State& state) {
  const auto& sc = proposed();
  const eeg::Montage montage = eeg::make_montage(sc.eeg.channels);
  const std::int64_t fs = sc.eeg.sampling_rate;
  const auto profile = eeg::draw_subject(run::to_population_params(sc.subjects), sc.subjects.population_seed, 0);
  const auto total = static_cast<std::int64_t>(kEegSeconds * static_cast<double>(fs));
  const std::int64_t block = fs / 10;  // 0.1 s, the loop's hop
  Eigen::MatrixXd out(static_cast<Eigen::Index>(montage.size()), block);
  double channel_samples = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    eeg::EegGenerator g(montage, fs, profile, eeg::GeneratorKey{.seed = 1, .subject = 0}, run::to_generator_options(sc.eeg));
    all_sources(g, kEegSeconds);
    state.ResumeTiming();
    for (std::int64_t done = 0; done < total; done += block) {
      g.generate(block, out);
      benchmark::DoNotOptimize(out.data());
    }
    channel_samples += static_cast<double>(total) * static_cast<double>(montage.size());
  }
  state.counters["channel_samples_per_s"] = benchmark::Counter(channel_samples, benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(montage.size()) + " ch x " + std::to_string(total) + " samples at " + std::to_string(fs) + " Hz");
}
BENCHMARK(BM_VsPy_EegGeneration)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- 2. The DC motor over a closed-loop voltage profile -----------------------------------

constexpr double kMotorSeconds = 10.0;
constexpr std::int64_t kTickNs = 10'000'000;  // the 10 ms control tick

// Eq. (11) held over tick k: s v0 exp(-lambda t_k), 0 once v0 exp(-lambda t_k) < epsilon; s
// starts at +1 and flips at 2, 4 and 6 s (three P300 reversals). The Python half's volts().
double profile_voltage(std::int64_t k, double v0, double lambda, double epsilon) {
  const double t = static_cast<double>(k * kTickNs) * 1e-9;
  const double envelope = v0 * std::exp(-lambda * t);
  if (envelope < epsilon) return 0.0;
  int flips = 0;
  for (double at : {2.0, 4.0, 6.0}) flips += t >= at ? 1 : 0;
  return (flips % 2 == 0 ? 1.0 : -1.0) * envelope;
}

void BM_VsPy_DcMotorProfile(benchmark::State& state) {
  const auto& sc = proposed();
  const plant::DcMotorParams params = run::to_motor_params(sc.plant.motor);
  const plant::SolverOptions solver = run::to_solver_options(sc.plant.solver);
  const auto& c = sc.rakshit2020.controller;
  const auto ticks = static_cast<std::int64_t>(std::llround(kMotorSeconds * 1e9 / static_cast<double>(kTickNs)));
  std::vector<double> volts(static_cast<std::size_t>(ticks));
  for (std::int64_t k = 0; k < ticks; ++k) volts[static_cast<std::size_t>(k)] = profile_voltage(k, c.v0, c.lambda, c.epsilon);
  double sim_s = 0.0;
  double final_angle = 0.0;
  long steps = 0;
  for (auto _ : state) {
    plant::DcMotor motor(params, solver);
    for (std::int64_t k = 0; k < ticks; ++k) {
      const auto r = motor.advance_to(static_cast<double>((k + 1) * kTickNs) * 1e-9, volts[static_cast<std::size_t>(k)]);
      if (!r.ok) {
        state.SkipWithError(r.reason.c_str());
        return;
      }
    }
    final_angle = motor.state().angle_rad;
    steps = motor.stats().steps;
    sim_s += kMotorSeconds;
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["cvode_steps_per_tick"] = static_cast<double>(steps) / static_cast<double>(ticks);
  char label[200];
  std::snprintf(label, sizeof label, "final_angle_rad=%.17g rtol=%g atol=%g v0=%g lambda=%g epsilon=%g", final_angle,
                solver.relative_tolerance, solver.absolute_tolerance, c.v0, c.lambda, c.epsilon);
  state.SetLabel(label);
}
BENCHMARK(BM_VsPy_DcMotorProfile)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---- 3. One decoder's decision --------------------------------------------------------------

constexpr int kWindowSamples = 200;  // 1 s at 200 Hz
constexpr int kTrainEpochs = 180;
constexpr int kTestWindows = 200;

int row_of(const std::vector<std::string>& channels, const std::string& name) {
  const auto it = std::find(channels.begin(), channels.end(), name);
  if (it == channels.end()) throw std::invalid_argument("no channel " + name);
  return static_cast<int>(it - channels.begin());
}

// The decoder's preprocessing applied to one raw window: CAR over every recorded channel, the
// decoder's channels, its band-pass run causally from rest over the window (scipy's sosfilt).
class WindowPreprocessor {
 public:
  WindowPreprocessor(const decoders::PreprocessSpec& spec, const std::vector<std::string>& recorded, double fs_hz)
      : spec_(spec), rows_(decoders::channel_rows(spec, recorded)),
        filter_(decoders::design_band(spec, fs_hz), static_cast<int>(rows_.size())) {}

  void process(const Eigen::MatrixXd& raw, Eigen::MatrixXd& out) {
    referenced_ = raw;
    if (spec_.common_average_reference) dsp::common_average_reference(referenced_);
    out.resize(static_cast<Eigen::Index>(rows_.size()), raw.cols());
    for (std::size_t i = 0; i < rows_.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = referenced_.row(rows_[i]);
    filter_.reset();
    filter_.process_in_place(out);
  }

 private:
  decoders::PreprocessSpec spec_;
  std::vector<int> rows_;
  dsp::SosFilter filter_;
  Eigen::MatrixXd referenced_;
};

// Synthetic raw windows (nine channels, uV), the Python half's recipe. MI: 5 uV white noise and a
// 12 Hz mu rhythm of 10 uV on C3 and C4, attenuated to 0.4 on C3 for right-hand imagery (label 2)
// and on C4 for left (label 1). P300: 5 uV noise and, for label 1, an 8 uV Gaussian bump
// (SD 50 ms) peaking 0.3 s into the window on Fz, Cz and Pz.
Eigen::MatrixXd raw_window(const std::vector<std::string>& ch, Family family, int label, kernel::RandomStream& rng) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(ch.size()), kWindowSamples);
  for (Eigen::Index c = 0; c < x.rows(); ++c)
    for (Eigen::Index t = 0; t < x.cols(); ++t) x(c, t) = 5.0 * rng.normal();
  if (family == Family::kMi) {
    const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const int c3 = row_of(ch, "C3"), c4 = row_of(ch, "C4");
    for (int t = 0; t < kWindowSamples; ++t) {
      const double s = 10.0 * std::sin(2.0 * std::numbers::pi * 12.0 * t / 200.0 + phase);
      x(c3, t) += (label == 2 ? 0.4 : 1.0) * s;
      x(c4, t) += (label == 1 ? 0.4 : 1.0) * s;
    }
  } else if (label == 1) {
    for (const char* name : {"Fz", "Cz", "Pz"}) {
      const int r = row_of(ch, name);
      for (int t = 0; t < kWindowSamples; ++t) {
        const double u = (t / 200.0 - 0.3) / 0.05;
        x(r, t) += 8.0 * std::exp(-0.5 * u * u);
      }
    }
  }
  return x;
}

std::unique_ptr<decoders::Decoder> reference_decoder(Family family, const std::string& key) {
  const run::DecoderFamilyPlan plan = run::decoder_family_plan(proposed(), family);
  for (const auto& r : plan.references)
    if (r.key == key) return r.make();
  throw std::invalid_argument("no reference decoder " + key);
}

void bench_decision(benchmark::State& state, Family family, const std::string& key) {
  const auto& sc = proposed();
  const auto& ch = sc.eeg.channels;
  const double fs = static_cast<double>(sc.eeg.sampling_rate);
  auto decoder = reference_decoder(family, key);
  WindowPreprocessor pre(decoder->preprocess(), ch, fs);
  auto rng = kernel::RandomStream::from_seed(16);
  const int classes = family == Family::kMi ? 3 : 2;
  std::vector<decoders::Epoch> train;
  for (int i = 0; i < kTrainEpochs; ++i) {
    decoders::Epoch e;
    e.label = i % classes;
    e.group = i / classes;
    pre.process(raw_window(ch, family, e.label, rng), e.data);
    train.push_back(std::move(e));
  }
  decoder->calibrate(train, rng);
  // Test windows: MI alternates left and right imagery (both stages run when stage 1 says "MI");
  // P300 alternates with and without the ERP.
  std::vector<Eigen::MatrixXd> windows;
  for (int i = 0; i < kTestWindows; ++i) windows.push_back(raw_window(ch, family, family == Family::kMi ? 1 + i % 2 : i % 2, rng));
  Eigen::MatrixXd filtered;
  std::size_t i = 0;
  double decisions = 0.0, nonzero = 0.0;
  for (auto _ : state) {
    pre.process(windows[i % windows.size()], filtered);
    const decoders::Decision d = decoder->decode(filtered);
    benchmark::DoNotOptimize(d);
    nonzero += d.label != 0 ? 1.0 : 0.0;
    decisions += 1.0;
    ++i;
  }
  state.counters["decisions_per_s"] = benchmark::Counter(decisions, benchmark::Counter::kIsRate);
  // MI: the share of decisions that went on to stage 2 (left / right); P300: detections.
  state.counters["nonzero_fraction"] = decisions > 0.0 ? nonzero / decisions : 0.0;
  state.SetLabel(decoder->name() + " (" + key + "), " + std::to_string(decoder->preprocess().channels.size()) + " of " +
                 std::to_string(ch.size()) + " ch, " + std::to_string(kWindowSamples) + " samples");
}

void BM_VsPy_MiCspLdaDecision(benchmark::State& state) { bench_decision(state, Family::kMi, "csp"); }
void BM_VsPy_P300WaveformLdaDecision(benchmark::State& state) { bench_decision(state, Family::kP300, "waveform"); }
BENCHMARK(BM_VsPy_MiCspLdaDecision)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_VsPy_P300WaveformLdaDecision)->Unit(benchmark::kMicrosecond)->UseRealTime();

// ---- 4. One full closed-loop movement -------------------------------------------------------

double simulated_seconds(const run::ExperimentOutput& out) {
  double end = 0.0;
  for (const auto& r : out.events.records()) end = std::max(end, r.time.seconds());
  return end;
}

// What the trial did, from its event log, to set beside the Python loop's: movements started,
// seconds the motor was driven (motion start to the controller's stop), P300 reversals.
struct LoopComposition {
  double movements = 0.0, driven_s = 0.0, reversals = 0.0;
};

LoopComposition composition(const run::ExperimentOutput& out) {
  LoopComposition c;
  double started = -1.0;
  for (const auto& r : out.events.records()) {
    if (r.source != "controller") continue;
    if (r.kind == "motion_start") {
      c.movements += 1.0;
      started = r.time.seconds();
    } else if ((r.kind == "stop" || r.kind == "timeout") && started >= 0.0) {
      c.driven_s += r.time.seconds() - started;
      started = -1.0;
    } else if (r.kind == "reversal") {
      c.reversals += 1.0;
    }
  }
  return c;
}

void bench_loop(benchmark::State& state, const scenario::Scenario& sc) {
  // Calibrates the reference decoders (or finds them in the cache) before the timing.
  (void)run::calibrate_online_decoders(sc, 0, {Family::kSsvep, Family::kMi, Family::kP300}, run::default_calibration_cache());
  double sim_s = 0.0;
  LoopComposition last;
  for (auto _ : state) {
    const auto out = run::run_closed_loop(sc);
    sim_s += simulated_seconds(out);
    benchmark::DoNotOptimize(out.trials_csv.data());
    state.PauseTiming();
    last = composition(out);
    state.ResumeTiming();
  }
  state.counters["movements"] = last.movements;
  state.counters["driven_s"] = last.driven_s;
  state.counters["reversals"] = last.reversals;
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_trial"] = sim_s / static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.SetLabel("arm " + sc.arm.kind + ", " + std::string(scenario::rakshit2020::to_string(sc.rakshit2020.online.source)) + " decoders");
}

void BM_VsPy_ClosedLoopMotorOnly(benchmark::State& state) {
  static const scenario::Scenario sc = load_proposed({"arm.kind=none", "online.source=reference", "controller.voltage_output=sampled"});
  bench_loop(state, sc);
}
void BM_VsPy_ClosedLoopOdeArm(benchmark::State& state) {
  static const scenario::Scenario sc = load_proposed({"online.source=reference", "controller.voltage_output=sampled"});
  bench_loop(state, sc);
}
BENCHMARK(BM_VsPy_ClosedLoopMotorOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VsPy_ClosedLoopOdeArm)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
