#include "engine/run/ha2021/meal_experiment.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "eeg_synth/subject_profile.hpp"
#include "engine/run/ha2021/meal_trial.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/run/subject_failures.hpp"
#include "engine/run/text_format.hpp"

namespace bcisim::run::ha2021 {
namespace {

using nlohmann::ordered_json;

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// Mean of a part over the completed meals; null when none.
ordered_json mean_or_null(const std::vector<double>& v) { return v.empty() ? ordered_json(nullptr) : ordered_json(mean_of(v)); }

// The figures of a set of meals (one subject's, or all).
ordered_json figures(const std::vector<MealRow>& rows, double listening_s, int false_activations) {
  int completed = 0, wrong = 0, failed = 0;
  std::vector<double> cycle, waiting, selecting, grabbing, feeding, eating, returning, spoon, energy;
  for (const MealRow& r : rows) {
    wrong += r.wrong_food();
    if (!r.completed) {
      ++failed;
      continue;
    }
    ++completed;
    waiting.push_back(r.eb_s - r.ready_s);
    selecting.push_back(r.food_s - r.eb_s);
    grabbing.push_back(r.feeding_s - r.food_s);
    feeding.push_back(r.at_mouth_s - r.feeding_s);
    eating.push_back(r.meal_end_s - r.at_mouth_s);
    returning.push_back(r.done_s - r.meal_end_s);
    cycle.push_back(r.done_s - r.eb_s);
    spoon.push_back(r.spoon_error_mm);
    energy.push_back(r.energy_j);
  }
  ordered_json f;
  f["meals"] = rows.size();
  f["completed"] = completed;
  f["failed"] = failed;
  f["wrong_food"] = wrong;
  f["false_activations"] = false_activations;
  f["listening_min"] = listening_s / 60.0;
  f["false_activations_per_min"] = listening_s > 0 ? false_activations / (listening_s / 60.0) : 0.0;
  f["cycle_s"] = mean_or_null(cycle);
  f["parts_s"] = {{"waiting", mean_or_null(waiting)},   {"selecting", mean_or_null(selecting)}, {"grabbing", mean_or_null(grabbing)},
                  {"feeding", mean_or_null(feeding)},   {"eating", mean_or_null(eating)},       {"returning", mean_or_null(returning)}};
  f["spoon_error_mm"] = mean_or_null(spoon);
  f["spoon_error_max_mm"] = spoon.empty() ? ordered_json(nullptr) : ordered_json(*std::max_element(spoon.begin(), spoon.end()));
  f["energy_per_meal_j"] = mean_or_null(energy);
  double total = 0;
  for (const MealRow& r : rows) total += r.energy_j;
  f["energy_j"] = total;
  return f;
}

// One meal of trials.csv: the foods as LED numbers 1-5 (as the offline trials.csv), a time or
// figure the meal never reached as an empty cell.
std::string csv_row(const MealRow& r) {
  std::string failure;
  for (const char c : r.failure) failure += c == '"' ? '\'' : c;
  if (!failure.empty()) failure = "\"" + failure + "\"";
  auto led = [](int container) { return container >= 0 ? std::to_string(container + 1) : std::string(); };
  auto time = [](double t_s) { return t_s >= 0 ? format_double("%.6f", t_s) : std::string(); };
  std::string line = std::to_string(r.subject) + "," + std::to_string(r.meal) + "," + led(r.wanted) + "," + led(r.served) + "," +
                     (r.wrong_food() ? "1" : "0") + "," + (r.false_activation ? "1" : "0") + "," + (r.completed ? "1" : "0") + "," + failure;
  for (const double t : {r.ready_s, r.eb_s, r.food_s, r.feeding_s, r.at_mouth_s, r.meal_end_s, r.done_s, r.spoon_error_mm}) {
    line += ',';
    line += time(t);
  }
  line += ',';
  line += format_double("%.6f", r.energy_j);
  line += ',';
  line += std::to_string(r.chewing_counted);
  line += '\n';
  return line;
}

std::string number_or_na(const ordered_json& v, const char* format) {
  return v.is_null() ? std::string("n/a") : format_double(format, v.get<double>());
}

std::string summary(const scenario::Scenario& sc, const ordered_json& t) {
  const auto& p = t["parts_s"];
  return sc.name + " (ha2021/meal, " + sc.ha2021.online.source + " detectors), seed " + std::to_string(sc.seed) + ": " +
         count_of(static_cast<std::size_t>(sc.subjects.count), "subject", "subjects") + " x " + std::to_string(sc.ha2021.meal.meals) + " meals\n" +
         "  completed " + std::to_string(t["completed"].get<int>()) + " of " + std::to_string(t["meals"].get<std::size_t>()) + ", wrong food " +
         std::to_string(t["wrong_food"].get<int>()) + ", false activations " + std::to_string(t["false_activations"].get<int>()) + " (" +
         format_double("%.3f", t["false_activations_per_min"].get<double>()) + "/min of listening)\n" +
         "  cycle " + number_or_na(t["cycle_s"], "%.2f") + " s (EB -> ready): selecting " + number_or_na(p["selecting"], "%.2f") + ", grabbing " +
         number_or_na(p["grabbing"], "%.2f") + ", feeding " + number_or_na(p["feeding"], "%.2f") + ", eating " + number_or_na(p["eating"], "%.2f") +
         ", returning " + number_or_na(p["returning"], "%.2f") + "; waiting before it " + number_or_na(p["waiting"], "%.2f") + " s\n" +
         "  spoon at the mouth " + number_or_na(t["spoon_error_mm"], "%.3f") + " mm (max " + number_or_na(t["spoon_error_max_mm"], "%.3f") +
         "), energy " + number_or_na(t["energy_per_meal_j"], "%.1f") + " J per meal\n";
}

}  // namespace

ExperimentOutput run_meal(const scenario::Scenario& sc, const Progress& progress) { return run_meal(sc, progress, {}); }

ExperimentOutput run_meal(const scenario::Scenario& sc, const Progress& progress, const std::function<MealFaults(std::uint64_t subject)>& faults) {
  ExperimentOutput out;
  const bool real = sc.ha2021.online.source == "real";
  std::string trace = "t_s,subject,meal,stage,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,q7_rad,v1_v,v2_v,v3_v,v4_v,v5_v,v6_v,v7_v\n";
  std::string* trace_ptr = sc.trace.enabled ? &trace : nullptr;
  std::vector<MealRow> all;
  double listening_s = 0;
  int false_activations = 0;
  ordered_json per_subject = ordered_json::array();
  std::vector<std::string> calibration_failures;  // "subject <k>: <reason>", in subject order
  for (std::int64_t k = 0; k < sc.subjects.count; ++k) {
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + k);
    const eeg::SubjectProfile profile = eeg::draw_subject(to_population_params(sc.subjects), sc.subjects.population_seed, index);
    const MealFaults subject_faults = faults ? faults(index) : MealFaults{};
    CalibratedMealDetectors detectors;
    if (real) {
      report(progress, "calibrating subject " + std::to_string(index), k, sc.subjects.count);
      try {
        detectors = calibrate_meal_detectors(sc, index, subject_faults.calibration);
      } catch (...) {
        // A detector that cannot be calibrated on the subject's session (no blink found, a dead
        // channel): the subject eats no meal, and the next subject is calibrated as usual, as
        // paper 1's closed loop does (issue 17).
        const std::string reason = current_failure_reason();
        out.events.begin_segment();
        out.events.record(kernel::Time{}, "calibration", "failure", {{"subject", static_cast<std::int64_t>(index)}, {"reason", reason}});
        ordered_json f = figures({}, 0.0, 0);
        f["subject"] = index;
        f["calibration_failed"] = reason;
        per_subject.push_back(f);
        calibration_failures.push_back("subject " + std::to_string(index) + ": " + reason);
        continue;
      }
    }
    report(progress, "subject " + std::to_string(index) + " eating", k, sc.subjects.count);
    const MealSession s = run_meal_session(sc, index, profile, real ? &detectors : nullptr, out.events, trace_ptr, subject_faults);
    ordered_json f = figures(s.rows, s.listening_s, s.false_activations);
    f["subject"] = index;
    per_subject.push_back(f);
    all.insert(all.end(), s.rows.begin(), s.rows.end());
    listening_s += s.listening_s;
    false_activations += s.false_activations;
  }
  report(progress, "done", sc.subjects.count, sc.subjects.count);
  const ordered_json total = figures(all, listening_s, false_activations);
  ordered_json& m = out.metrics;
  m["scenario"] = sc.name;
  m["experiment"] = "ha2021/meal";
  m["seed"] = sc.seed;
  m["detectors"] = sc.ha2021.online.source;
  m["subjects"] = sc.subjects.count;
  m["meals_per_subject"] = sc.ha2021.meal.meals;
  m["sampling_rate_hz"] = sc.eeg.sampling_rate;
  // Only when a calibration failed: a sound run's keys are as before (the baselines compare each leaf).
  if (!calibration_failures.empty()) m["calibrations_failed"] = calibration_failures.size();
  m["meal"] = total;
  m["per_subject"] = per_subject;
  out.trials_csv =
      "subject,meal,wanted,served,wrong_food,false_activation,completed,failure,ready_s,eb_s,food_s,feeding_s,at_mouth_s,meal_end_s,done_s,"
      "spoon_error_mm,energy_j,chewing_counted\n";
  for (const MealRow& r : all) out.trials_csv += csv_row(r);
  if (sc.trace.enabled) out.trace_csv = trace;
  out.summary = summary(sc, total);
  for (const std::string& f : calibration_failures) out.summary += "calibration failed, no meals: " + f + "\n";
  return out;
}

}  // namespace bcisim::run::ha2021
