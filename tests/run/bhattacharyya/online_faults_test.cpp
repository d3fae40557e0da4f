// Issue 17, numerical faults in paper 3's online loop (engine/run/bhattacharyya/online_experiment):
// a NaN in the recorded EEG reaches the MI decoder, which refuses the window. The run fails with
// "non-finite EEG reached the MI decoder" (no hit, no deviation), the next run goes on as in a run
// without the fault, and metrics.json holds no NaN.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "engine/run/bhattacharyya/online_experiment.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST(OnlineFaults, NonFiniteEegFailsTheRunAtTheDecoderAndTheNextRunIsAsWithoutIt) {
  const auto sc = scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/bhattacharyya_online.yaml",
                                          {"subjects.count=1", "online.runs_per_subject=2", "online.max_duration=5"});
  const auto fs = static_cast<std::int64_t>(sc.eeg.sampling_rate);
  const auto sound = run::bhattacharyya::run_online(sc, {});
  // A NaN 2 s into run 0 (one sample of every channel).
  const auto out = run::bhattacharyya::run_online(sc, {}, [fs](std::uint64_t, int run) {
    run::bhattacharyya::OnlineRunFaults f;
    if (run != 0) return f;
    f.eeg = [at = 2 * fs](Eigen::MatrixXd& block, std::int64_t first) {
      if (first <= at && at < first + block.cols()) block.col(at - first).setConstant(std::numeric_limits<double>::quiet_NaN());
    };
    return f;
  });
  const auto& m = out.metrics;
  const std::string reason = "non-finite EEG reached the MI decoder";
  ASSERT_TRUE(m.contains("failed_runs")) << m.dump(1);
  EXPECT_EQ(m["failed_runs"].get<int>(), 1);
  ASSERT_EQ(m["run_failures"].size(), 1u);
  EXPECT_EQ(m["run_failures"][0], (nlohmann::ordered_json{{"subject", 0}, {"run", 0}, {"reason", reason}}));
  const auto failures = out.events.select("failure", "bci");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(std::get<std::string>(*failures[0]->field("reason")), reason);
  EXPECT_NE(out.summary.find("failed: subject 0 run 0: " + reason), std::string::npos) << out.summary;
  // Run 0: no hit and no deviation; run 1: the sound run's row.
  const auto rows = lines_of(out.trials_csv), sound_rows = lines_of(sound.trials_csv);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("0,0,", 0), 0u);
  EXPECT_NE(rows[1].find(",0,5.000,,"), std::string::npos) << rows[1];  // success 0, time = max_duration, no deviation
  EXPECT_EQ(rows[2], sound_rows[2]);
  EXPECT_FALSE(sound.metrics.contains("failed_runs"));
  EXPECT_FALSE(sound.metrics.contains("run_failures"));
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
}

TEST(OnlineFaults, ADecoderThatCannotBeCalibratedFailsTheSubjectWithItsReasonAndTheNextSubjectRuns) {
  // A NaN in subject 0's training features: the decoder is refused ("non-finite feature ..."),
  // subject 0 runs no run, subject 1 runs as in the sound run.
  const auto sc = scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/bhattacharyya_online.yaml",
                                          {"subjects.count=2", "online.runs_per_subject=1", "online.max_duration=5"});
  const auto sound = run::bhattacharyya::run_online(sc, {});
  const auto out = run::bhattacharyya::run_online(sc, {}, [](std::uint64_t subject, int) {
    run::bhattacharyya::OnlineRunFaults f;
    if (subject == 0) f.calibration = [](run::bhattacharyya::TrainingFeatures& features) { features.x(5, 1) = std::numeric_limits<double>::quiet_NaN(); };
    return f;
  });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("calibrations_failed")) << m.dump(1);
  EXPECT_EQ(m["calibrations_failed"].get<int>(), 1);
  const std::string reason = m["per_subject"][0]["calibration_failed"].get<std::string>();
  EXPECT_EQ(reason.rfind("non-finite feature 1 of window 5", 0), 0u) << reason;
  EXPECT_EQ(m["per_subject"][0]["hits"].get<int>(), 0);
  EXPECT_EQ(m["per_subject"][1], sound.metrics["per_subject"][1]);
  ASSERT_EQ(out.events.select("failure", "calibration").size(), 1u);
  EXPECT_NE(out.summary.find("calibration failed, no runs: subject 0: " + reason), std::string::npos) << out.summary;
  // trials.csv: subject 1's run only, as in the sound run.
  const auto rows = lines_of(out.trials_csv), sound_rows = lines_of(sound.trials_csv);
  ASSERT_EQ(rows.size(), 2u) << out.trials_csv;
  EXPECT_EQ(rows[1], sound_rows[2]);
  EXPECT_FALSE(sound.metrics.contains("calibrations_failed"));
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
}
