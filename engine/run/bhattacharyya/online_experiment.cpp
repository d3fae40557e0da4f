#include "engine/run/bhattacharyya/online_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "eeg_synth/brain_events.hpp"
#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"
#include "engine/kernel/random.hpp"
#include "engine/kernel/simulator.hpp"
#include "engine/run/bhattacharyya/arm_motion.hpp"
#include "engine/run/bhattacharyya/decoder_options.hpp"
#include "engine/run/bhattacharyya/planner_options.hpp"
#include "engine/run/bhattacharyya/training_features.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/run/text_format.hpp"
#include "models/arm/bhattacharyya_2dof.hpp"
#include "models/control/bhattacharyya/motor_imagery_commands.hpp"
#include "engine/run/subject_failures.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/subject/bhattacharyya/reaching_person.hpp"

namespace bcisim::run::bhattacharyya {
namespace {

using kernel::Time;
using nlohmann::ordered_json;
namespace ctl = control::bhattacharyya;
namespace dec = decoders::bhattacharyya;
namespace person = subject::bhattacharyya;

// Table 3 of the paper (13 subjects x 20 runs).
constexpr double kPaperSuccessPct = 85.0;
constexpr double kPaperDeviationPct = 4.75;
constexpr double kPaperTimeS[] = {73, 81, 87, 89, 96};  // to (30,30), (30,60), (60,60), (60,90), (90,90)

person::ReachingPersonOptions person_options(const scenario::bhattacharyya::OnlineConfig& o) {
  person::ReachingPersonOptions p;
  p.mapping = o.mapping == "shoulder_moves_phi" ? person::JointMapping::kShoulderMovesPhi : person::JointMapping::kShoulderMovesTheta;
  p.order = o.order == "phi_first" ? person::JointOrder::kPhiFirst
            : o.order == "theta_first" ? person::JointOrder::kThetaFirst
                                       : person::JointOrder::kLargerErrorFirst;
  p.tolerance_deg = o.tolerance;
  return p;
}

// Table 1's set-points stay inside planner.limits (the planner's and the arm's range).
ctl::CommandTableOptions command_options(const scenario::bhattacharyya::Sections& b) {
  const auto& o = b.online;
  ctl::CommandTableOptions c;
  c.shoulder_moves_phi = o.mapping == "shoulder_moves_phi";
  c.step_deg = o.step;
  c.clamp_at_target = o.clamp_at_target;
  c.lower_limit_deg = b.planner.limits.lower;
  c.upper_limit_deg = b.planner.limits.upper;
  return c;
}

// The label (0..6) of an imagined movement; 0 for rest.
int label_of(const person::Imagery& i) {
  if (i.side == subject::MiSide::kNone) return 0;
  const int side = i.side == subject::MiSide::kLeft ? 1 : 2;
  const int part = i.part == subject::MiPart::kFinger ? 1 : i.part == subject::MiPart::kElbow ? 2 : 3;
  return dec::movement_label(side, part);
}

eeg::MotorImagery imagined(const person::Imagery& i) {
  static constexpr eeg::MotorImagery kByLabel[] = {eeg::MotorImagery::kLeftHand,    eeg::MotorImagery::kLeftFinger,  eeg::MotorImagery::kLeftElbow,
                                                   eeg::MotorImagery::kLeftShoulder, eeg::MotorImagery::kRightFinger, eeg::MotorImagery::kRightElbow,
                                                   eeg::MotorImagery::kRightShoulder};
  return kByLabel[label_of(i)];
}

}  // namespace

OnlineRunResult simulate_online_run(const scenario::Scenario& sc, std::uint64_t index, int run, const dec::MiTreeDecoder* decoder,
                                    kernel::EventLog& log, const OnlineRunFaults& faults) {
  const auto& b = sc.bhattacharyya;
  const auto& o = b.online;
  const double fs_hz = static_cast<double>(sc.eeg.sampling_rate);
  const auto run_key = static_cast<std::uint64_t>(run);
  kernel::RandomStream target_rng(kernel::StreamKey{.seed = sc.seed, .subject = index, .trial = run_key, .path = "online/target"});
  kernel::RandomStream oracle_rng(kernel::StreamKey{.seed = sc.seed, .subject = index, .trial = run_key, .path = "online/oracle"});
  kernel::RandomStream planner_rng(kernel::StreamKey{.seed = sc.seed, .subject = index, .trial = run_key, .path = "online/planner"});
  OnlineRunResult r;
  r.target = static_cast<int>(target_rng.uniform_index(o.target_theta.size()));
  const ctl::SetPoint target{o.target_theta[static_cast<std::size_t>(r.target)], o.target_phi[static_cast<std::size_t>(r.target)]};
  const ctl::SetPoint start{o.start[0], o.start[1]};
  const person::ReachingPersonOptions seeing = person_options(o);
  const ctl::CommandTableOptions table = command_options(b);
  const ctl::TwoLinkArmGeometry geometry = to_arm_geometry(b.planner.arm);
  const ctl::PlannerOptions planner = to_planner_options(b.planner);
  const ctl::SegmentOptimizer optimizer = segment_optimizer(b.planner, o.optimizer, planner_rng);
  const auto subject_field = kernel::Field("subject", static_cast<std::int64_t>(index));
  const auto run_field = kernel::Field("run", run);
  log.begin_segment();

  // The brain and the decoder's stream (the real decoder only: the oracle twin needs no EEG).
  std::unique_ptr<eeg::EegGenerator> generator;
  std::unique_ptr<decoders::StreamPreprocessor> stream;
  const auto window = static_cast<Eigen::Index>(std::llround(b.decoder.window * fs_hz));
  Eigen::MatrixXd recent;  // decoder channels x the last `window` samples
  if (decoder != nullptr) {
    const eeg::SubjectProfile profile = eeg::draw_subject(to_population_params(sc.subjects), sc.subjects.population_seed, index);
    generator = std::make_unique<eeg::EegGenerator>(eeg::make_montage(sc.eeg.channels), sc.eeg.sampling_rate, profile,
                                                    eeg::GeneratorKey{.seed = sc.seed, .subject = index, .trial = 1000 + run_key},
                                                    to_generator_options(sc.eeg));
    generator->set_spontaneous_blinks(b.protocol.spontaneous_blinks, Time{});
    stream = std::make_unique<decoders::StreamPreprocessor>(decoder->preprocess(), sc.eeg.channels, fs_hz);
    recent = Eigen::MatrixXd::Zero(stream->output_channels(), window);
  }

  kernel::Simulator sim;
  // The ODE arm (online.ode_arm): one 1 ms tick per physics event, following the segment the last
  // decision planned (held at its end, or at the start pose before the first decision).
  std::unique_ptr<TwoLinkArmMotion> arm;
  std::optional<ctl::PlannedSegment> followed;
  Time followed_from{};
  double arm_start_electrical_j = 0.0;
  if (o.ode_arm) {
    arm::bhattacharyya_2dof::Options ao;
    ao.start_theta_rad = start.theta_deg * ctl::kPi / 180.0;
    ao.start_phi_rad = start.phi_deg * ctl::kPi / 180.0;
    std::string error;
    try {
      arm = TwoLinkArmMotion::create(arm::bhattacharyya_2dof::arm_options(ao), control::ServoDesign{}, &error);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (!arm) {
      r.arm_failure = error;
    } else {
      r.arm_driven = true;
      arm_start_electrical_j = arm->arm().energy().electrical_input_j;
      const Time tick = Time::from_seconds_rounded(1e-3);
      const ctl::ArmPose hold = ctl::ArmPose::from_deg(start.theta_deg, start.phi_deg);
      sim.schedule_every(tick, tick, kernel::Phase::physics, [&, hold] {
        if (!r.arm_failure.empty()) return;
        const ReferenceFn reference = [&](double t_s, control::JointReference& out) {
          out.position_rad.assign({hold.theta_rad, hold.phi_rad});
          out.velocity_rad_s.assign({0.0, 0.0});
          out.acceleration_rad_s2.assign({0.0, 0.0});
          if (!followed) return;
          const double local = std::clamp(t_s - followed_from.seconds(), 0.0, followed->boundary.duration_s);
          const ctl::ArmMotion m = ctl::motion_at(followed->segment, local);
          out.position_rad = {m.theta.angle_rad, m.phi.angle_rad};
          const bool inside = t_s - followed_from.seconds() < followed->boundary.duration_s;
          out.velocity_rad_s = {m.theta.velocity_rad_s, m.phi.velocity_rad_s};
          out.acceleration_rad_s2 = {inside ? m.theta.acceleration_rad_s2 : 0.0, inside ? m.phi.acceleration_rad_s2 : 0.0};
        };
        const TrackReport step = arm->follow(reference, 1);
        if (!step.ok()) {
          r.arm_failure = step.failure;
          return;
        }
        r.arm_max_error_deg = std::max({r.arm_max_error_deg, step.max_abs_error_rad[0] * 180.0 / ctl::kPi, step.max_abs_error_rad[1] * 180.0 / ctl::kPi});
        r.arm_saturated_ticks += step.saturated_ticks;
      });
    }
  }
  ctl::SetPoint setpoint = start;
  double theta_velocity = 0.0, phi_velocity = 0.0;  // rad/s at the current via-point
  person::Imagery intention = person::intended_imagery(seeing, {start.theta_deg, start.phi_deg}, {target.theta_deg, target.phi_deg});
  auto imagine = [&](Time at) {
    if (!generator) return;
    generator->stop_motor_imagery(at);
    if (intention.side != subject::MiSide::kNone) generator->start_motor_imagery(imagined(intention), at);
  };
  imagine(Time{});
  const Time lead_in = Time::from_seconds_rounded(o.lead_in);
  const Time period = Time::from_seconds_rounded(b.decoder.window);
  const Time end = lead_in + Time::from_seconds_rounded(o.max_duration);
  bool finished = false;

  // The block buffers outlive the periodic event that fills them.
  const Time block = Time::from_seconds_rounded(sc.eeg.block_duration);
  const auto block_samples = static_cast<std::int64_t>(std::llround(sc.eeg.block_duration * fs_hz));
  Eigen::MatrixXd raw, filtered;
  std::int64_t recorded = 0;  // samples so far
  if (generator) {
    raw.resize(static_cast<Eigen::Index>(sc.eeg.channels.size()), block_samples);
    filtered.resize(stream->output_channels(), block_samples);
    sim.schedule_every(block, block, kernel::Phase::eeg, [&] {
      generator->generate(block_samples, raw);
      if (faults.eeg) faults.eeg(raw, recorded);
      recorded += block_samples;
      stream->process(raw, filtered);
      // Keep the last `window` samples (block <= window in every shipped scenario; a longer
      // block keeps its tail).
      const Eigen::Index n = std::min<Eigen::Index>(block_samples, window);
      recent.leftCols(window - n) = recent.rightCols(window - n).eval();
      recent.rightCols(n) = filtered.rightCols(n);
    });
  }
  sim.schedule_every(period, lead_in, kernel::Phase::decode, [&] {
    if (finished) return;
    const Time now = sim.now();
    const int wanted = label_of(intention);
    int label = wanted;
    if (decoder != nullptr) {
      const decoders::Decision d = decoder->decode(recent);
      if (d.rejected) {
        // A NaN or an infinity in the window: no evidence either way, and the arm cannot be
        // steered blind. The run fails with the reason (as an arm failure does).
        r.decoder_failure = "non-finite EEG reached the MI decoder";
        log.record(now, "bci", "failure", {subject_field, run_field, {"reason", r.decoder_failure}});
        finished = true;
        sim.stop();
        return;
      }
      label = d.label;
    } else if (!oracle_rng.bernoulli(o.oracle_accuracy)) {
      // A miss: one of the six other outputs, uniformly.
      const auto other = static_cast<int>(oracle_rng.uniform_index(6));
      label = other < wanted ? other : other + 1;
    }
    ++r.decisions;
    r.intended_correct += label == wanted;
    const ctl::ArmCommand command = ctl::command_of_label(label, table);
    const ctl::SetPoint next = ctl::apply_command(command, setpoint, target, table);
    const ctl::SegmentBoundary boundary{ctl::ArmPose::from_deg(setpoint.theta_deg, setpoint.phi_deg), theta_velocity, phi_velocity,
                                        ctl::ArmPose::from_deg(next.theta_deg, next.phi_deg), b.planner.segment_duration};
    const ctl::PlannedSegment segment = ctl::plan_segment(geometry, boundary, planner, optimizer);
    if (arm) {
      followed = segment;
      followed_from = now;
    }
    r.energy_j_s += segment.energy_integral_J_s;
    theta_velocity = segment.segment.theta.end_velocity_rad_s();
    phi_velocity = segment.segment.phi.end_velocity_rad_s();
    setpoint = next;
    log.record(now, "bci", "decision",
               {subject_field, run_field, {"intended", wanted}, {"decoded", label}, {"command", ctl::to_string(command)},
                {"theta_deg", setpoint.theta_deg}, {"phi_deg", setpoint.phi_deg}, {"energy_j_s", segment.energy_integral_J_s}});
    const Time segment_end = now + Time::from_seconds_rounded(b.planner.segment_duration);
    if (person::on_target(seeing, {setpoint.theta_deg, setpoint.phi_deg}, {target.theta_deg, target.phi_deg})) {
      r.success = true;
      r.time_s = (segment_end - lead_in).seconds();
      finished = true;
      // The ODE arm still has the last segment to move (its energy counts); the plan is done.
      if (arm) {
        sim.schedule(segment_end, kernel::Phase::record, [&] { sim.stop(); });
      } else {
        sim.stop();
      }
      return;
    }
    if (now + period >= end || !r.arm_failure.empty()) {
      finished = true;
      sim.stop();
      return;
    }
    // The person sees the new set-point and, after the reaction time, imagines the next step.
    intention = person::intended_imagery(seeing, {setpoint.theta_deg, setpoint.phi_deg}, {target.theta_deg, target.phi_deg});
    imagine(now + Time::from_seconds_rounded(o.reaction));
  });
  sim.run_until(end + period);
  r.simulated_s = sim.now().seconds();
  r.final_setpoint = setpoint;
  if (arm) r.arm_electrical_j = arm->arm().energy().electrical_input_j - arm_start_electrical_j;
  if (!r.arm_failure.empty() || !r.decoder_failure.empty()) r.success = false;
  if (!r.success) {
    const double left = std::hypot(target.theta_deg - setpoint.theta_deg, target.phi_deg - setpoint.phi_deg);
    const double initial = std::hypot(target.theta_deg - start.theta_deg, target.phi_deg - start.phi_deg);
    r.deviation_pct = initial > 0 ? 100.0 * left / initial : 0.0;
    r.time_s = o.max_duration;
  }
  if (r.arm_driven) {
    log.record(sim.now(), "arm", "run_end",
               {subject_field, run_field, {"electrical_j", r.arm_electrical_j}, {"max_error_deg", r.arm_max_error_deg},
                {"saturated_ticks", r.arm_saturated_ticks}, {"status", r.arm_failure.empty() ? std::string("ok") : "failed: " + r.arm_failure}});
  }
  log.record(sim.now(), "bci", "run_end",
             {subject_field, run_field, {"target", r.target}, {"success", r.success}, {"time_s", r.time_s}, {"decisions", r.decisions},
              {"energy_j_s", r.energy_j_s}});
  return r;
}

std::optional<dec::MiTreeDecoder> calibrate_online_decoder(const scenario::Scenario& sc, std::uint64_t index, double* windows,
                                                           const std::function<void(TrainingFeatures&)>& fault) {
  const auto& b = sc.bhattacharyya;
  if (b.online.decoder == "oracle") return std::nullopt;
  TrainingFeatures f = training_features(sc, index, Filtering::kCausal);
  if (fault) fault(f);
  refuse_non_finite(f);
  std::optional<dec::MiTreeDecoder> decoder;
  decoder.emplace(to_tree_options(b.decoder, b.decoder.classifier), node_factory(b.decoder, b.decoder.classifier));
  decoder->fit_features(f.x, f.label);
  if (windows != nullptr) *windows = static_cast<double>(f.label.size());
  return decoder;
}

namespace {

// A reason inside a CSV field: commas and line breaks become spaces.
std::string csv_free(std::string s) {
  for (char& c : s) {
    if (c == ',' || c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

ExperimentOutput run_online(const scenario::Scenario& sc, const Progress& progress) { return run_online(sc, progress, {}); }

ExperimentOutput run_online(const scenario::Scenario& sc, const Progress& progress,
                            const std::function<OnlineRunFaults(std::uint64_t subject, int run)>& faults) {
  const auto& b = sc.bhattacharyya;
  const auto& o = b.online;
  const bool oracle = o.decoder == "oracle";
  ExperimentOutput out;
  // With online.ode_arm, three more columns: the ODE arm's electrical energy, largest tracking
  // error and status ("ok" or "failed: <reason>").
  out.trials_csv = "subject,run,target_theta_deg,target_phi_deg,success,time_s,deviation_pct,decisions,intended_correct,energy_j_s,final_theta_deg,final_phi_deg";
  out.trials_csv += o.ode_arm ? ",arm_electrical_j,arm_max_error_deg,arm_status\n" : "\n";
  std::vector<double> successes, deviations, energies, arm_electrical, arm_error;
  std::int64_t decisions = 0, decisions_as_intended = 0;
  std::int64_t failed_runs = 0;     // the ODE arm's
  ordered_json run_failures = ordered_json::array();  // every failed run, whatever failed
  std::vector<std::string> calibration_failures;      // "subject <k>: <reason>", in subject order
  std::vector<std::vector<double>> times(o.target_theta.size());
  std::vector<int> runs_per_target(o.target_theta.size(), 0);
  ordered_json subjects = ordered_json::array();
  const std::int64_t total = sc.subjects.count * o.runs_per_subject;
  for (std::int64_t i = 0; i < sc.subjects.count; ++i) {
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + i);
    double calibration_windows = 0;
    std::optional<dec::MiTreeDecoder> decoder;
    try {
      decoder = calibrate_online_decoder(sc, index, &calibration_windows, faults ? faults(index, 0).calibration : nullptr);
    } catch (...) {
      // A decoder that cannot be calibrated on the subject's training sessions: the subject runs
      // no run, and the next subject is calibrated as usual, as paper 1's closed loop does (issue 17).
      const std::string reason = current_failure_reason();
      out.events.begin_segment();
      out.events.record(Time{}, "calibration", "failure", {{"subject", static_cast<std::int64_t>(index)}, {"reason", reason}});
      subjects.push_back(ordered_json{{"subject", index}, {"hits", 0}, {"calibration_failed", reason}});
      calibration_failures.push_back("subject " + std::to_string(index) + ": " + reason);
      continue;
    }
    int subject_hits = 0;
    for (std::int64_t run = 0; run < o.runs_per_subject; ++run) {
      report(progress, "runs", i * o.runs_per_subject + run, total);
      const OnlineRunResult r = simulate_online_run(sc, index, static_cast<int>(run), decoder ? &*decoder : nullptr, out.events,
                                                    faults ? faults(index, static_cast<int>(run)) : OnlineRunFaults{});
      successes.push_back(r.success ? 100.0 : 0.0);
      subject_hits += r.success;
      const std::string& failure = r.decoder_failure.empty() ? r.arm_failure : r.decoder_failure;
      const bool failed = !failure.empty();
      failed_runs += !r.arm_failure.empty();
      if (failed) run_failures.push_back({{"subject", index}, {"run", run}, {"reason", failure}});
      // A failed run (the ODE arm or its controller, the decoder) is not a hit, and has no deviation.
      if (!r.success && !failed) deviations.push_back(r.deviation_pct);
      if (r.arm_driven && !failed) {
        arm_electrical.push_back(r.arm_electrical_j);
        arm_error.push_back(r.arm_max_error_deg);
      }
      energies.push_back(r.energy_j_s);
      decisions += r.decisions;
      decisions_as_intended += r.intended_correct;
      ++runs_per_target[static_cast<std::size_t>(r.target)];
      if (r.success) times[static_cast<std::size_t>(r.target)].push_back(r.time_s);
      out.trials_csv += std::to_string(index) + "," + std::to_string(run) + "," + format_double("%g", o.target_theta[static_cast<std::size_t>(r.target)]) +
                        "," + format_double("%g", o.target_phi[static_cast<std::size_t>(r.target)]) + "," + (r.success ? "1" : "0") + "," +
                        format_double("%.3f", r.time_s) + "," + (r.success || failed ? std::string() : format_double("%.3f", r.deviation_pct)) + "," +
                        std::to_string(r.decisions) + "," + std::to_string(r.intended_correct) + "," + format_double("%.6f", r.energy_j_s) + "," +
                        format_double("%g", r.final_setpoint.theta_deg) + "," + format_double("%g", r.final_setpoint.phi_deg);
      if (o.ode_arm) {
        // Appended piece by piece: GCC 12's false -Wrestrict on "lit" + std::string (PR105651).
        out.trials_csv += ',';
        if (!failed) out.trials_csv += format_double("%.6f", r.arm_electrical_j);
        out.trials_csv += ',';
        if (!failed) out.trials_csv += format_double("%.4f", r.arm_max_error_deg);
        out.trials_csv += ',';
        out.trials_csv += failed ? "failed: " : "ok";
        if (failed) out.trials_csv += csv_free(failure);
      }
      out.trials_csv += "\n";
    }
    ordered_json s{{"subject", index}, {"hits", subject_hits}};
    if (!oracle) s["calibration_windows"] = calibration_windows;
    subjects.push_back(s);
  }
  report(progress, "runs", total, total);
  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "bhattacharyya/online";
  out.metrics["seed"] = sc.seed;
  out.metrics["decoder"] = oracle ? "oracle" : "tree:" + b.decoder.classifier;
  out.metrics["subjects"] = sc.subjects.count;
  out.metrics["runs_per_subject"] = o.runs_per_subject;
  // Over the runs run (null when every subject's calibration failed).
  out.metrics["successful_hits_pct"] = successes.empty() ? ordered_json() : ordered_json(mean_of(successes));
  out.metrics["deviation_unsuccessful_pct"] = deviations.empty() ? ordered_json() : ordered_json(mean_of(deviations));
  out.metrics["unsuccessful_runs"] = deviations.size();
  // Only when a run failed: a sound run's keys are as before (the baselines compare each leaf).
  if (!run_failures.empty()) {
    out.metrics["failed_runs"] = run_failures.size();
    out.metrics["run_failures"] = run_failures;
  }
  if (!calibration_failures.empty()) out.metrics["calibrations_failed"] = calibration_failures.size();
  if (o.ode_arm) {
    double worst = 0.0;
    for (double e : arm_error) worst = std::max(worst, e);
    out.metrics["ode_arm"] = ordered_json{{"failed_runs", failed_runs},
                                          {"electrical_per_run_j", arm_electrical.empty() ? ordered_json() : ordered_json(mean_of(arm_electrical))},
                                          {"max_tracking_error_deg", worst}};
  }
  ordered_json targets = ordered_json::array();
  for (std::size_t t = 0; t < o.target_theta.size(); ++t) {
    ordered_json row{{"theta_deg", o.target_theta[t]}, {"phi_deg", o.target_phi[t]}, {"runs", runs_per_target[t]}, {"hits", times[t].size()}};
    row["time_s"] = times[t].empty() ? ordered_json() : ordered_json(mean_of(times[t]));
    if (t < std::size(kPaperTimeS)) row["paper_time_s"] = kPaperTimeS[t];
    targets.push_back(row);
  }
  out.metrics["targets"] = targets;
  out.metrics["energy_per_run_j_s"] = energies.empty() ? ordered_json() : ordered_json(mean_of(energies));
  // Pooled over every decision of every run (a mean of per-run rates would weigh a one-decision
  // run like a 240-decision one, and a run ends on a correct decision when it hits).
  const double online_accuracy_pct = decisions > 0 ? 100.0 * static_cast<double>(decisions_as_intended) / static_cast<double>(decisions) : 0.0;
  out.metrics["online_accuracy_pct"] = online_accuracy_pct;
  out.metrics["decisions"] = decisions;
  out.metrics["per_subject"] = subjects;
  // The arm's link lengths, for drawing its poses (scripts/plot.py bhattacharyya-run).
  out.metrics["arm"] = ordered_json{{"upper_length_m", b.planner.arm.upper_length}, {"fore_length_m", b.planner.arm.fore_length}};
  out.metrics["start_deg"] = o.start;
  out.metrics["segment_duration_s"] = b.planner.segment_duration;
  out.metrics["paper"] = ordered_json{{"successful_hits_pct", kPaperSuccessPct}, {"deviation_unsuccessful_pct", kPaperDeviationPct}};

  std::string& t = out.summary;
  t = sc.name + " (bhattacharyya/online), seed " + std::to_string(sc.seed) + ": " + count_of(static_cast<std::size_t>(sc.subjects.count), "subject", "subjects") +
      " x " + std::to_string(o.runs_per_subject) + " runs, decoder " + out.metrics["decoder"].get<std::string>() + ", a decision every " +
      format_double("%g", b.decoder.window) + " s, planner " + o.optimizer + ", stop after " + format_double("%g", o.max_duration) + " s\n";
  t += "Table 3 (ours | paper): successful hits " + format_double("%.1f", mean_of(successes)) + " % | 85 %; deviation of the unsuccessful " +
       (deviations.empty() ? std::string("n/a (none)") : format_double("%.2f", mean_of(deviations)) + " %") + " | 4.75 %\n";
  t += "  time to the target (s):";
  for (std::size_t k = 0; k < o.target_theta.size(); ++k) {
    t += " (" + format_double("%g", o.target_theta[k]) + ", " + format_double("%g", o.target_phi[k]) + ") " +
         (times[k].empty() ? std::string("n/a") : format_double("%.1f", mean_of(times[k]))) + " [" + std::to_string(times[k].size()) + "/" +
         std::to_string(runs_per_target[k]) + "]" + (k < std::size(kPaperTimeS) ? " | " + format_double("%g", kPaperTimeS[k]) : std::string()) + ";";
  }
  t += "\n  energy per run " + format_double("%.1f", mean_of(energies)) + " J s; decoder online accuracy against the intention " +
       format_double("%.1f", online_accuracy_pct) + " % of " + std::to_string(decisions) + " decisions\n";
  if (o.ode_arm) {
    t += "  ODE arm: motors drew " + (arm_electrical.empty() ? std::string("n/a") : format_double("%.1f", mean_of(arm_electrical)) + " J") +
         " per run, largest tracking error " + format_double("%.2f", out.metrics["ode_arm"]["max_tracking_error_deg"].get<double>()) + " deg, " +
         std::to_string(failed_runs) + " failed runs\n";
  }
  for (const std::string& f : calibration_failures) t += "  calibration failed, no runs: " + f + "\n";
  for (const auto& f : run_failures)
    t += "  failed: subject " + f["subject"].dump() + " run " + f["run"].dump() + ": " + f["reason"].get<std::string>() + "\n";
  return out;
}

}  // namespace bcisim::run::bhattacharyya
