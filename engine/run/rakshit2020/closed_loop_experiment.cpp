#include "engine/run/rakshit2020/closed_loop_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "eeg_synth/subject_profile.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/rakshit2020/closed_loop_trial.hpp"
#include "engine/run/rakshit2020/movement_record.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/run/text_format.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "models/arm/arm_factory.hpp"
#include "engine/run/rakshit2020/closed_loop_arm.hpp"

namespace bcisim::run {
namespace {

using nlohmann::ordered_json;
using Strategy = scenario::rakshit2020::ControlStrategy;
using Family = scenario::rakshit2020::DecoderFamily;

std::string_view strategy_name(const scenario::Scenario& sc) { return scenario::choice_name(scenario::rakshit2020::kStrategyChoices, sc.rakshit2020.controller.strategy); }

// Table IX of the paper, for the side-by-side summary.
struct PaperFigures {
  double ess_pct, overshoot_pct, settling_s, success_pct;
};
PaperFigures paper_figures(Strategy s) {
  switch (s) {
    case Strategy::kP300Reversal: return {0.20, 4.2, 24.0, 90.2};
    case Strategy::kMiErrp: return {2.1, 4.9, 31.0, 85.6};
    case Strategy::kMiOnly: return {7.73, 5.4, 35.0, 48.3};
  }
  return {};
}

// The Table IX summary printed by `bcisim run`. A statistic over no movement is "n/a", never a
// number that looks like a perfect result; every mean and median states its n.
std::string closed_loop_summary(const scenario::Scenario& sc, const ControlAggregate& a, const PaperFigures& paper) {
  auto cell = [](const std::optional<double>& v) { return v ? format_double("%10.3f", *v) : std::string("       n/a"); };
  auto line = [&](const char* label, const SummaryStat& st, const std::string& count, double paper_value) {
    char paper_text[32];
    std::snprintf(paper_text, sizeof paper_text, "%8.2f", paper_value);
    std::string l = std::string("  ") + label + cell(st.mean) + cell(st.median) + "   ";
    std::string c = count;
    c.resize(std::max<std::size_t>(c.size(), 24), ' ');
    return l + c + paper_text + "\n";
  };
  const auto count = static_cast<std::size_t>(sc.subjects.count), trials = static_cast<std::size_t>(sc.rakshit2020.task.trials);
  std::string out = "Closed loop (" + std::string(strategy_name(sc)) + ", " + std::string(scenario::rakshit2020::to_string(sc.rakshit2020.online.source)) +
                    " decoders, arm " + sc.arm.kind + "): " +
                    count_of(count, "subject", "subjects") + " x " + count_of(trials, "trial", "trials") + ", " +
                    count_of(a.movements, "movement", "movements") + " (" + std::to_string(a.with_motion) + " in the means, " +
                    std::to_string(a.failed) + " failed, " + std::to_string(a.movements - a.with_motion - a.failed) + " without motion)\n";
  out += "Table IX         mean    median   n                           paper\n";
  out += line("e_ss (%) ", a.ess, count_of(a.ess.n, "movement", "movements"), paper.ess_pct);
  out += line("M_p (%)  ", a.overshoot, count_of(a.overshoot.n, "movement", "movements"), paper.overshoot_pct);
  out += line("t_s (s)  ", a.settling, std::to_string(a.settling.n) + " of " + std::to_string(a.ess.n) + " settled", paper.settling_s);
  SummaryStat sr;
  sr.mean = a.success;
  sr.n = a.movements;
  if (a.movements == 0) sr.mean.reset();
  std::string sr_line = line("SR (%)   ", sr, "of " + count_of(a.movements, "movement", "movements"), paper.success_pct);
  // SR is a rate over every movement: no median.
  const std::size_t median_at = std::string("  SR (%)   ").size() + 10;
  sr_line.replace(median_at, 10, std::string(10, ' '));
  out += sr_line;
  return out;
}

// The trace rows of one subject with the movement column (the second) moved from the subject's
// numbering to the run's (+ base).
std::string renumber_trace_movements(const std::string& rows, std::int64_t base) {
  if (base == 0) return rows;
  std::string out;
  out.reserve(rows.size() + rows.size() / 16);
  std::size_t at = 0;
  while (at < rows.size()) {
    const std::size_t end = rows.find('\n', at);
    const std::size_t line_end = end == std::string::npos ? rows.size() : end;
    const std::size_t c1 = rows.find(',', at);
    const std::size_t c2 = rows.find(',', c1 + 1);
    out.append(rows, at, c1 + 1 - at);
    out += std::to_string(std::stoll(rows.substr(c1 + 1, c2 - c1 - 1)) + base);
    out.append(rows, c2, line_end - c2);
    if (end != std::string::npos) out += '\n';
    at = line_end + 1;
  }
  return out;
}

}  // namespace

ExperimentOutput run_closed_loop(const scenario::Scenario& sc, const Progress& progress) { return run_closed_loop(sc, progress, {}); }

ExperimentOutput run_closed_loop(const scenario::Scenario& sc, const Progress& progress, const ClosedLoopFaults& faults) {
  ExperimentOutput out;
  const Strategy strategy = sc.rakshit2020.controller.strategy;
  const std::vector<Family> families = families_of(strategy);
  // The arm is built for every trial; a URDF or option the arm library refuses is bad input,
  // reported before anything runs (the URDF's own file:line:col is in the reason where it has one).
  if (auto probe = arm::make_arm_plant(to_arm_options(sc)); !probe) {
    throw scenario::ScenarioError::with_message(scenario::Origin{sc.arm.urdf.empty() ? std::string("arm") : sc.arm.urdf.string(), 0, 0},
                                                "arm", probe.error);
  }
  std::string trace = "t_s,movement,subject,trial,link,angle_deg,target_deg,voltage_v\n";
  // Each subject (calibration and trials) is simulated on its own, on worker_threads() threads,
  // into its own slot: its rows, events and trace number its movements from 0. The slots are
  // merged in subject order and the numbers made run-wide there, so the output is the bytes of
  // one subject after the other whatever the thread count.
  struct SubjectSlot {
    std::vector<MovementRow> rows;
    kernel::EventLog events;
    std::string trace;
    ordered_json json;
    std::string calibration_failure;  // why the subject's decoders could not be calibrated
  };
  std::vector<SubjectSlot> slots(static_cast<std::size_t>(sc.subjects.count));
  const std::int64_t total = sc.subjects.count * sc.rakshit2020.task.trials;
  std::atomic<std::int64_t> done{0};
  std::mutex progress_mutex;
  const auto trial_progress = [&](const std::string& what) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    report(progress, what, done.load(), total);
  };
  parallel_for(slots.size(), [&](std::size_t k) {
    SubjectSlot& slot = slots[k];
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + static_cast<std::int64_t>(k));
    const eeg::SubjectProfile profile = eeg::draw_subject(to_population_params(sc.subjects), sc.subjects.population_seed, index);
    CalibratedDecoders real;
    std::vector<Family> real_families;
    for (const Family f : families)
      if (scenario::rakshit2020::decoder_source(sc.rakshit2020.online, f) != scenario::rakshit2020::DecoderSource::kOracle) real_families.push_back(f);  // real or reference
    if (!real_families.empty()) {
      trial_progress("calibrating subject " + std::to_string(index));
      try {
        real = calibrate_online_decoders(sc, index, real_families, sc.rakshit2020.online.cache ? default_calibration_cache() : std::filesystem::path{},
                                         faults.calibration);
      } catch (const CalibrationFailure& e) {
        // No decoder, no trial: the subject's trials are not run (nor counted as movements), and
        // the next subject is calibrated as usual.
        slot.calibration_failure = e.what();
        slot.events.begin_segment();
        slot.events.record(kernel::Time{}, "calibration", "failure",
                           {{"subject", static_cast<std::int64_t>(index)}, {"reason", slot.calibration_failure}});
      }
    }
    for (std::int64_t trial = 0; trial < sc.rakshit2020.task.trials && slot.calibration_failure.empty(); ++trial) {
      trial_progress("subject " + std::to_string(index) + " trial " + std::to_string(trial));
      const TrialFaults trial_faults = faults.trial ? faults.trial(index, static_cast<std::uint64_t>(trial)) : TrialFaults{};
      auto r = run_closed_loop_trial(sc, index, static_cast<std::uint64_t>(trial), profile, &real, slot.events, sc.trace.enabled ? &slot.trace : nullptr,
                                     static_cast<std::int64_t>(slot.rows.size()), trial_faults);
      slot.rows.insert(slot.rows.end(), r.begin(), r.end());
      ++done;
    }
    if (!slot.calibration_failure.empty()) done += sc.rakshit2020.task.trials;
    ControlAggregate a = aggregate(slot.rows);
    slot.json["subject"] = index;
    if (!slot.calibration_failure.empty()) slot.json["calibration_failed"] = slot.calibration_failure;
    slot.json["control"] = a.json;
  });
  std::vector<MovementRow> all;
  ordered_json per_subject = ordered_json::array();
  std::vector<std::string> calibration_failures;  // "subject <k>: <reason>", in subject order
  for (SubjectSlot& slot : slots) {
    if (!slot.calibration_failure.empty())
      calibration_failures.push_back("subject " + slot.json["subject"].dump() + ": " + slot.calibration_failure);
    const auto base = static_cast<std::int64_t>(all.size());
    for (MovementRow& row : slot.rows) row.id += base;
    out.events.append(std::move(slot.events), [base](kernel::EventRecord& r) {
      for (kernel::Field& f : r.fields)
        if (f.key == "movement") f.value = std::get<std::int64_t>(f.value) + base;
    });
    if (sc.trace.enabled) trace += renumber_trace_movements(slot.trace, base);
    all.insert(all.end(), slot.rows.begin(), slot.rows.end());
    per_subject.push_back(std::move(slot.json));
    slot = SubjectSlot{};
  }
  report(progress, "done", done.load(), total);
  ControlAggregate a = aggregate(all);
  const PaperFigures paper = paper_figures(strategy);
  out.metrics["experiment"] = "closed_loop";
  out.metrics["strategy"] = strategy_name(sc);
  out.metrics["decoders"] = scenario::rakshit2020::to_string(sc.rakshit2020.online.source);
  ordered_json sources;
  for (const Family f : families) sources[std::string(scenario::rakshit2020::to_string(f))] = scenario::rakshit2020::to_string(scenario::rakshit2020::decoder_source(sc.rakshit2020.online, f));
  out.metrics["decoder_sources"] = sources;
  out.metrics["arm"] = sc.arm.kind;
  out.metrics["subjects"] = sc.subjects.count;
  out.metrics["trials_per_subject"] = sc.rakshit2020.task.trials;
  // Only when some calibration failed: the metrics of a sound run keep their keys (the
  // regression baselines compare every leaf).
  if (!calibration_failures.empty()) out.metrics["calibrations_failed"] = calibration_failures.size();
  out.metrics["control"] = a.json;
  ordered_json paper_json;
  paper_json["table"] = "IX";
  paper_json["ess_pct"] = paper.ess_pct;
  paper_json["overshoot_pct"] = paper.overshoot_pct;
  paper_json["settling_s"] = paper.settling_s;
  paper_json["success_pct"] = paper.success_pct;
  out.metrics["paper"] = paper_json;
  out.metrics["per_subject"] = per_subject;
  out.trials_csv = trials_csv(all);
  if (sc.trace.enabled) out.trace_csv = trace;

  out.summary = closed_loop_summary(sc, a, paper);
  for (const std::string& f : calibration_failures) out.summary += "calibration failed, no trials: " + f + "\n";
  return out;
}

}  // namespace bcisim::run
