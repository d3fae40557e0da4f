// Issue 17, numerical faults in paper 2's offline evaluation (engine/run/ha2021/offline_experiment):
// a subject whose evaluation throws fails alone, with its reason; the other subjects' figures
// are those of a run without the fault, the means are over them, metrics.json holds no NaN or
// infinity, and the run completes. The faults are injected into the subject's recording through
// run::ha2021::OfflineRecordingFault (no scenario reaches them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/ha2021/offline_experiment.hpp"
#include "engine/run/parallel.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

using run_test::non_finite_numbers;

// Two subjects, two trials each: the smallest session the leave-one-trial-out calibration uses.
scenario::Scenario small() {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/ha2021_offline.yaml", {"subjects.count=2", "protocol.trials=2"});
}

Eigen::Index row_of(const run::ha2021::OfflineRecording& rec, const std::string& name) {
  return static_cast<Eigen::Index>(std::find(rec.channels.begin(), rec.channels.end(), name) - rec.channels.begin());
}

// Subject `which`'s FPz electrode dead (all zeros): the blink detector finds no blink peak to
// calibrate its thresholds on, and throws.
run::ha2021::OfflineRecordingFault dead_fpz(std::uint64_t which) {
  return [which](std::uint64_t subject, run::ha2021::OfflineRecording& rec) {
    if (subject == which) rec.data.row(row_of(rec, "FPz")).setZero();
  };
}

// The subject column of trials.csv, per row.
std::vector<int> subjects_of(const std::string& csv) {
  std::vector<int> out;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) out.push_back(std::stoi(line.substr(0, line.find(','))));
  return out;
}

// Every object of the tree holding a per_subject_<x> array beside its <x>, with its path.
void each_figure(const nlohmann::ordered_json& j, const std::string& path,
                 const std::function<void(const std::string&, const nlohmann::ordered_json&, const nlohmann::ordered_json&)>& f) {
  if (!j.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    if (key.rfind("per_subject_", 0) == 0 && j.contains(key.substr(12))) f(path + "." + key.substr(12), j[key.substr(12)], value);
    each_figure(value, path + "." + key, f);
  }
}

// The value at the same path of another tree.
const nlohmann::ordered_json& at(const nlohmann::ordered_json& j, const std::string& path) {
  const nlohmann::ordered_json* p = &j;
  std::size_t from = 1;
  while (from <= path.size()) {
    const std::size_t dot = std::min(path.find('.', from), path.size());
    p = &p->at(path.substr(from, dot - from));
    from = dot + 1;
  }
  return *p;
}

}  // namespace

TEST(Ha2021OfflineFailures, ADetectorThatCannotCalibrateFailsItsSubjectAndTheOtherKeepsItsFigures) {
  const scenario::Scenario sc = small();
  const run::ExperimentOutput sound = run::ha2021::run_offline_evaluation(sc, {});
  const run::ExperimentOutput out = run::ha2021::run_offline_evaluation(sc, {}, dead_fpz(0));
  const auto& m = out.metrics;

  const std::string reason = run_test::only_failure_reason(m, 0);
  ASSERT_FALSE(reason.empty());
  std::printf("subject 0: %s\n", reason.c_str());
  EXPECT_EQ(reason, "ha2021 blink detector: calibration needs epochs of label 1 (deliberate blinks) with peaks");

  // Subject 0's entries null, subject 1's those of the sound run, every mean subject 1's.
  int figures = 0;
  each_figure(m, "", [&](const std::string& path, const nlohmann::ordered_json& mean, const nlohmann::ordered_json& per) {
    SCOPED_TRACE(path);
    ++figures;
    ASSERT_EQ(per.size(), 2u);
    EXPECT_TRUE(per[0].is_null());
    ASSERT_TRUE(per[1].is_number());
    const auto& sound_per = [&]() -> const nlohmann::ordered_json& {
      const std::size_t dot = path.rfind('.');
      return at(sound.metrics, path.substr(0, dot) + ".per_subject_" + path.substr(dot + 1));
    }();
    EXPECT_EQ(per[1].get<double>(), sound_per[1].get<double>());
    EXPECT_EQ(mean.get<double>(), per[1].get<double>());
  });
  EXPECT_GE(figures, 4 + 2 * 4 + 2 * 4);  // eb and emg (2 each), ssvep's 4 conditions (2 each), msi and cca (4 each)
  EXPECT_EQ(m["ssvep"]["accuracy_pct"], m["ssvep"]["conditions"][m["ssvep"]["headline_condition"].get<std::string>()]["accuracy_pct"]);
  EXPECT_EQ(m["session_min"], sound.metrics["session_min"]);
  EXPECT_EQ(m["subjects"].get<int>(), 2);

  // trials.csv: subject 1's rows only, the same bytes as in the sound run.
  for (int s : subjects_of(out.trials_csv)) EXPECT_EQ(s, 1);
  EXPECT_FALSE(subjects_of(out.trials_csv).empty());
  EXPECT_NE(sound.trials_csv.find(out.trials_csv.substr(out.trials_csv.find('\n') + 1)), std::string::npos);

  ASSERT_EQ(out.events.select("failure", "evaluation").size(), 1u);
  EXPECT_NE(out.summary.find("  failed: subject 0: " + reason + "\n"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);

  // The same bytes on two threads (each subject in its own slot, merged in order).
  run::set_worker_threads(2);
  const run::ExperimentOutput two = run::ha2021::run_offline_evaluation(sc, {}, dead_fpz(0));
  run::set_worker_threads(1);
  EXPECT_EQ(two.metrics.dump(), m.dump());
  EXPECT_EQ(two.trials_csv, out.trials_csv);
  EXPECT_EQ(two.summary, out.summary);
}

TEST(Ha2021OfflineFailures, ANonFiniteRecordingIsRefusedWithItsPlace) {
  // Without the refusal a NaN ends the subject anyway, but with a reason that depends on where it
  // lands and does not say why (FPz: find_peaks' non-finite samples; Oz: "inverse_sqrt_psd:
  // eigendecomposition failed"; T7: "the calibration median must be > 0").
  const run::ExperimentOutput out = run::ha2021::run_offline_evaluation(small(), {}, [](std::uint64_t subject, run::ha2021::OfflineRecording& rec) {
    if (subject == 1) rec.data(row_of(rec, "T7"), 1000) = std::numeric_limits<double>::quiet_NaN();
  });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  ASSERT_EQ(m["subjects_failed"].size(), 1u);
  EXPECT_EQ(m["subjects_failed"][0]["subject"].get<int>(), 1);
  EXPECT_EQ(m["subjects_failed"][0]["reason"].get<std::string>(), "non-finite EEG in the recording (channel T7, sample 1000)");
  EXPECT_TRUE(m["emg"]["per_subject_accuracy_pct"][1].is_null());
  EXPECT_EQ(m["emg"]["per_subject_accuracy_pct"][0], m["emg"]["accuracy_pct"]);
  for (int s : subjects_of(out.trials_csv)) EXPECT_EQ(s, 0);
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(Ha2021OfflineFailures, EverySubjectFailingGivesNullMeansAndNoNaN) {
  const scenario::Scenario sc = small();
  const auto both = [](std::uint64_t, run::ha2021::OfflineRecording& rec) {
    rec.data(row_of(rec, "Oz"), 10) = std::numeric_limits<double>::infinity();
  };
  const run::ExperimentOutput out = run::ha2021::run_offline_evaluation(sc, {}, both);
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  ASSERT_EQ(m["subjects_failed"].size(), 2u);
  for (int k : {0, 1}) {
    EXPECT_EQ(m["subjects_failed"][k]["subject"].get<int>(), k);
    EXPECT_EQ(m["subjects_failed"][k]["reason"].get<std::string>(), "non-finite EEG in the recording (channel Oz, sample 10)");
  }
  int figures = 0;
  each_figure(m, "", [&](const std::string& path, const nlohmann::ordered_json& mean, const nlohmann::ordered_json& per) {
    SCOPED_TRACE(path);
    ++figures;
    EXPECT_TRUE(mean.is_null());
    ASSERT_EQ(per.size(), 2u);
    for (const auto& v : per) EXPECT_TRUE(v.is_null());
  });
  EXPECT_GE(figures, 20);
  EXPECT_TRUE(m["ssvep"]["accuracy_pct"].is_null());
  EXPECT_TRUE(m["session_min"].is_null());
  EXPECT_EQ(m["eb"]["found_by_cwt_fallback"].get<int>(), 0);
  EXPECT_TRUE(subjects_of(out.trials_csv).empty());
  EXPECT_EQ(out.events.select("failure", "evaluation").size(), 2u);
  EXPECT_NE(out.summary.find("  EB:  none % (paper 94.67)"), std::string::npos) << out.summary;
  EXPECT_NE(out.summary.find("  failed: subject 1: non-finite EEG"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(Ha2021OfflineFailures, ASoundRunHasNoFailureKeysEventsOrLines) {
  const run::ExperimentOutput out = run::ha2021::run_offline_evaluation(small(), {}, {});
  EXPECT_FALSE(out.metrics.contains("subjects_failed"));
  EXPECT_TRUE(out.events.select("failure", "evaluation").empty());
  EXPECT_EQ(out.summary.find("failed"), std::string::npos) << out.summary;
  EXPECT_EQ(subjects_of(out.trials_csv).size(), 2u * 5u * 2u);  // 2 subjects x 2 trials x 5 cycles
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
}
