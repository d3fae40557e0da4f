// Issue 17, numerical faults in paper 2's online meal (engine/run/ha2021/meal_trial): a NaN in the
// recorded EEG reaches a detector, which refuses the window (decoders::rejected_window()). The
// open meal fails with "non-finite EEG reached the <detector> detector" and the subject's session
// ends; the next subject eats as in a run without the fault, and metrics.json holds no NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "engine/run/ha2021/meal_experiment.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

scenario::Scenario meal(std::vector<std::string> sets) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/ha2021_meal.yaml", sets);
}

// A NaN in subject 0's EEG from 3 s on (one sample of every channel of the block that holds it):
// the causal filters carry it into every later window.
run::ha2021::MealFaults nan_in_subject_0(std::uint64_t subject, double fs_hz) {
  run::ha2021::MealFaults f;
  if (subject != 0) return f;
  const auto at = static_cast<std::int64_t>(3.0 * fs_hz);
  f.eeg = [at](Eigen::MatrixXd& block, std::int64_t first) {
    if (first <= at && at < first + block.cols()) block.col(at - first).setConstant(std::numeric_limits<double>::quiet_NaN());
  };
  return f;
}

}  // namespace

TEST(MealFaults, NonFiniteEegFailsTheOpenMealWithItsDetectorAndTheNextSubjectEatsAsWithoutIt) {
  const auto sc = meal({"subjects.count=2", "meal.meals=1"});
  const double fs = static_cast<double>(sc.eeg.sampling_rate);
  const auto sound = run::ha2021::run_meal(sc, {});
  const auto out = run::ha2021::run_meal(sc, {}, [fs](std::uint64_t subject) { return nan_in_subject_0(subject, fs); });
  const auto& m = out.metrics;
  const auto& s0 = m["per_subject"][0];
  EXPECT_EQ(s0["meals"].get<int>(), 1);
  EXPECT_EQ(s0["failed"].get<int>(), 1);
  EXPECT_EQ(s0["completed"].get<int>(), 0);
  EXPECT_TRUE(s0["cycle_s"].is_null());
  // Waiting for his triple blink, the blink detector is the one that meets the NaN.
  const std::string reason = "non-finite EEG reached the blink detector";
  const auto failures = out.events.select("failure", "bci");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(std::get<std::string>(*failures[0]->field("reason")), reason);
  EXPECT_NE(out.trials_csv.find(reason), std::string::npos) << out.trials_csv;
  // Subject 1 eats as in the sound run.
  EXPECT_EQ(m["per_subject"][1], sound.metrics["per_subject"][1]);
  EXPECT_EQ(sound.metrics["meal"]["failed"].get<int>(), 0);
  EXPECT_TRUE(sound.events.select("failure", "bci").empty());
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(out.trials_csv.find(bad), std::string::npos) << bad << "\n" << out.trials_csv;
}

TEST(MealFaults, ADetectorThatCannotBeCalibratedFailsTheSubjectWithItsReasonAndTheNextSubjectEats) {
  // Subject 0's FPz is dead (all zeros) in the offline session his detectors are calibrated on:
  // the blink detector finds no blink to set its thresholds from. He eats no meal; subject 1 eats
  // as in the sound run.
  const auto sc = meal({"subjects.count=2", "meal.meals=1"});
  const auto sound = run::ha2021::run_meal(sc, {});
  const auto out = run::ha2021::run_meal(sc, {}, [](std::uint64_t subject) {
    run::ha2021::MealFaults f;
    if (subject == 0) {
      f.calibration = [](run::ha2021::OfflineRecording& rec) {
        const auto row = std::find(rec.channels.begin(), rec.channels.end(), "FPz") - rec.channels.begin();
        rec.data.row(static_cast<Eigen::Index>(row)).setZero();
      };
    }
    return f;
  });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("calibrations_failed")) << m.dump(1);
  EXPECT_EQ(m["calibrations_failed"].get<int>(), 1);
  const std::string reason = m["per_subject"][0]["calibration_failed"].get<std::string>();
  std::printf("subject 0: %s\n", reason.c_str());
  EXPECT_NE(reason.find("blink detector"), std::string::npos) << reason;
  EXPECT_EQ(m["per_subject"][0]["meals"].get<int>(), 0);
  EXPECT_TRUE(m["per_subject"][0]["cycle_s"].is_null());
  EXPECT_EQ(m["per_subject"][1], sound.metrics["per_subject"][1]);
  EXPECT_EQ(m["meal"]["meals"].get<int>(), 1);  // subject 1's
  const auto failures = out.events.select("failure", "calibration");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(std::get<std::string>(*failures[0]->field("reason")), reason);
  EXPECT_NE(out.summary.find("calibration failed, no meals: subject 0: " + reason), std::string::npos) << out.summary;
  EXPECT_EQ(out.trials_csv.find("\n0,"), std::string::npos) << out.trials_csv;  // no meal row of subject 0
  EXPECT_FALSE(sound.metrics.contains("calibrations_failed"));
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
}
