// Issue 17, numerical faults in paper 1's closed loop (engine/run/rakshit2020): a gain above the
// Section IV stability margin, a motor solver that fails, an ODE arm that explodes, a NaN or an
// infinity reaching a decoder, a calibration whose covariance is singular. Each ends what it hits
// (the movement as "failed: <reason>", or the subject's calibration with its reason), the run
// goes on with the next trial or subject, and metrics.json holds no NaN or infinity. The faults
// that no scenario can reach are injected through run::ClosedLoopFaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/rakshit2020/closed_loop_experiment.hpp"
#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

using run_test::non_finite_numbers;

struct Row {
  int subject = 0, trial = 0;
  std::string status;
};

// trials.csv's rows (subject, trial, status), with the quoting of csv_field (a reason may hold a comma).
std::vector<Row> rows_of(const std::string& csv) {
  std::vector<Row> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header: subject, trial and status are columns 2, 3 and 7
  while (std::getline(lines, line)) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"') {
        if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
          cells.back() += '"';
          ++i;
        } else {
          quoted = !quoted;
        }
      } else if (c == ',' && !quoted) {
        cells.emplace_back();
      } else {
        cells.back() += c;
      }
    }
    rows.push_back({std::stoi(cells.at(1)), std::stoi(cells.at(2)), cells.at(6)});
  }
  return rows;
}

bool known_ending(const std::string& status) {
  if (status == "ok" || status == "no_selection" || status == "no_motion" || status == "time_limit") return true;
  return status.rfind("failed: ", 0) == 0 && status.size() > std::string("failed: ").size();
}

// Every row ended in a known way, no text cell holds a NaN or an infinity, no metric either.
void expect_sound_output(const run::ExperimentOutput& out) {
  for (const Row& r : rows_of(out.trials_csv)) EXPECT_TRUE(known_ending(r.status)) << r.status;
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(out.trials_csv.find(bad), std::string::npos) << bad << " in\n" << out.trials_csv;
  EXPECT_EQ(non_finite_numbers(out.metrics), 0) << out.metrics.dump(1);
}

std::set<std::pair<int, int>> trials_of(const std::vector<Row>& rows) {
  std::set<std::pair<int, int>> s;
  for (const Row& r : rows) s.insert({r.subject, r.trial});
  return s;
}

scenario::Scenario load(const std::string& name, std::vector<std::string> sets) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/" + name, sets);
}

// Perfect oracle twins: the controller, the person and the plant alone.
std::vector<std::string> perfect(std::vector<std::string> extra) {
  std::vector<std::string> s{"online.source=oracle",
                             "online.ssvep_oracle.accuracy=1", "online.ssvep_oracle.false_positive_rate=0",
                             "online.mi_oracle.accuracy=1", "online.mi_oracle.false_positive_rate=0",
                             "online.p300_oracle.accuracy=1", "online.p300_oracle.false_positive_rate=0",
                             "subjects.count=1"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

// Faults in trial `which` of every subject only.
run::ClosedLoopFaults in_trial(std::uint64_t which, run::TrialFaults faults) {
  run::ClosedLoopFaults f;
  f.trial = [which, faults](std::uint64_t, std::uint64_t trial) { return trial == which ? faults : run::TrialFaults{}; };
  return f;
}

// The failed rows of a trial, and whether any other trial failed with the same reason text.
std::vector<std::string> failures_in(const std::vector<Row>& rows, int trial) {
  std::vector<std::string> out;
  for (const Row& r : rows)
    if (r.trial == trial && r.status.rfind("failed: ", 0) == 0) out.push_back(r.status);
  return out;
}

}  // namespace

TEST(NumericalFaults, AGainAboveTheStabilityMarginRunsEveryMovementToAnEndWithoutNaN) {
  // controller.v0 is the K of eq. (19): the linear loop of Section IV is unstable above 4.11
  // (tests/run/plant_step_test.cpp); 24 V is the most a scenario allows. eq. (11)'s voltage still
  // decays, so the simulated loop ends every movement, however far it swings: time limit, a
  // joint limit (failed, with the joint), or at rest.
  for (const char* arm : {"none", "jaco_ode"}) {
    SCOPED_TRACE(arm);
    const auto out = run::execute(run::rakshit2020_experiments(),
                                  load("rakshit2020_proposed.yaml", perfect({"controller.v0=24", "task.trials=3", std::string("arm.kind=") + arm})));
    const auto rows = rows_of(out.trials_csv);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(trials_of(rows).size(), 3u);  // every trial ran
    EXPECT_EQ(out.metrics["control"]["movements"].get<std::size_t>(), rows.size());
    for (const Row& r : rows) std::printf("[%s] trial %d: %s\n", arm, r.trial, r.status.c_str());
    expect_sound_output(out);
  }
}

TEST(NumericalFaults, AMotorSolverFailureFailsItsMovementAndTheNextTrialRuns) {
  // The motors' CVODE allowed one internal step per communication step gives up (CV_TOO_MUCH_WORK),
  // in trial 0 only; trial 1 has its own arm and motors.
  run::TrialFaults one_step;
  one_step.arm = [](arm::ArmOptions& o) { o.solver.max_internal_steps = 1; };
  const auto sc = load("rakshit2020_proposed.yaml", perfect({"task.trials=2"}));
  const auto out = run::run_closed_loop(sc, {}, in_trial(0, one_step));
  const auto rows = rows_of(out.trials_csv);
  const auto failed = failures_in(rows, 0);
  ASSERT_EQ(failed.size(), 1u) << out.trials_csv;
  std::printf("motor solver failure: %s\n", failed[0].c_str());
  EXPECT_NE(failed[0].find(": motor: CV_TOO_MUCH_WORK at t = "), std::string::npos) << failed[0];
  EXPECT_EQ(failed[0].rfind("failed: driven joint j2n6s300_joint_", 0), 0u) << failed[0];
  EXPECT_TRUE(failures_in(rows, 1).empty()) << out.trials_csv;
  EXPECT_GE(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.trial == 1; }), 3);  // its three links
  EXPECT_EQ(out.metrics["control"]["failed"].get<int>(), 1);
  EXPECT_EQ(out.events.select("failure", "arm").size(), 1u);
  expect_sound_output(out);

  // The scenario's own key fails every trial's first movement the same way; the run still goes
  // through every trial and writes its metrics.
  const auto all = run::execute(run::rakshit2020_experiments(),
                                load("rakshit2020_proposed.yaml", perfect({"task.trials=2", "plant.solver.max_internal_steps=1"})));
  const auto all_rows = rows_of(all.trials_csv);
  EXPECT_EQ(trials_of(all_rows).size(), 2u);
  for (const Row& r : all_rows) EXPECT_NE(r.status.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.status;
  EXPECT_EQ(all.metrics["control"]["failed"].get<std::size_t>(), all_rows.size());
  EXPECT_EQ(all.metrics["control"]["success_pct"].get<double>(), 0.0);
  EXPECT_TRUE(all.metrics["control"]["ess_pct"].is_null());  // no movement to average
  expect_sound_output(all);
}

TEST(NumericalFaults, AnExplodingArmFailsItsMovementAndTheNextTrialRuns) {
  // From 7 s on in trial 0, every joint's armature gets 1e5 V: the link that moves next races off
  // (models/arm catches it after the step: above 50 rad/s it has diverged); trial 1 is sound.
  run::TrialFaults absurd;
  absurd.voltages = [](std::vector<plant::VoltageProfile>& v, double t_s) {
    if (t_s >= 7.0)
      for (auto& p : v) p = plant::VoltageProfile::constant(1e5);
  };
  const auto sc = load("rakshit2020_proposed.yaml", perfect({"task.trials=2"}));
  const auto out = run::run_closed_loop(sc, {}, in_trial(0, absurd));
  const auto rows = rows_of(out.trials_csv);
  const auto failed = failures_in(rows, 0);
  ASSERT_EQ(failed.size(), 1u) << out.trials_csv;
  std::printf("exploding arm: %s\n", failed[0].c_str());
  EXPECT_EQ(failed[0].rfind("failed: joint j2n6s300_joint_", 0), 0u) << failed[0];
  EXPECT_NE(failed[0].find(" diverged (link speed "), std::string::npos) << failed[0];
  EXPECT_TRUE(failures_in(rows, 1).empty()) << out.trials_csv;
  EXPECT_GE(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.trial == 1; }), 3);
  expect_sound_output(out);
}

TEST(NumericalFaults, ANonFiniteVoltageBeforeAnyMovementFailsTheTrialAsAnAttempt) {
  // A NaN reaches the plant at the trial's first physics step, in the lead-in before the person
  // has decided on a link: no movement is open, so the failure is recorded as an attempt without
  // motion at the link the person would have chosen; trial 1 is sound.
  run::TrialFaults nan;
  nan.voltages = [](std::vector<plant::VoltageProfile>& v, double) { v[1] = plant::VoltageProfile::constant(std::nan("")); };
  const auto sc = load("rakshit2020_proposed.yaml", perfect({"task.trials=2"}));
  const auto out = run::run_closed_loop(sc, {}, in_trial(0, nan));
  const auto rows = rows_of(out.trials_csv);
  ASSERT_EQ(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.trial == 0; }), 1) << out.trials_csv;
  EXPECT_EQ(failures_in(rows, 0), std::vector<std::string>{"failed: non-finite voltage for driven joint 1 at t = 0 s"}) << out.trials_csv;
  EXPECT_TRUE(failures_in(rows, 1).empty()) << out.trials_csv;
  EXPECT_GE(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.trial == 1; }), 3);
  expect_sound_output(out);
}

TEST(NumericalFaults, NonFiniteEegFailsTheTrialAtTheDecoderAndTheNextTrialRuns) {
  // The MI-only baseline with the MI reference decoder (CSP + LDA: calibrated in seconds), the
  // motors alone. In trial 0 a NaN, in trial 1 an infinity reaches one EEG sample at 7 s, while
  // the BCI listens to MI; trial 2 is sound.
  const auto sc = load("rakshit2020_mi_only.yaml", {"subjects.count=1", "task.trials=3", "arm.kind=none", "calibration.repetitions=7",
                                                    "online.source=reference", "online.cache=false"});
  const auto corrupt = [](double value) {
    run::TrialFaults f;
    f.eeg = [value](Eigen::MatrixXd& block, std::int64_t first_sample) {
      const std::int64_t at = 7 * 200;  // 7 s at 200 Hz
      if (at >= first_sample && at < first_sample + block.cols()) block(2, at - first_sample) = value;
    };
    return f;
  };
  run::ClosedLoopFaults faults;
  faults.trial = [&](std::uint64_t, std::uint64_t trial) {
    if (trial == 0) return corrupt(std::numeric_limits<double>::quiet_NaN());
    if (trial == 1) return corrupt(std::numeric_limits<double>::infinity());
    return run::TrialFaults{};
  };
  const auto out = run::run_closed_loop(sc, {}, faults);
  const auto rows = rows_of(out.trials_csv);
  for (int trial : {0, 1}) {
    const auto failed = failures_in(rows, trial);
    ASSERT_EQ(failed.size(), 1u) << out.trials_csv;
    EXPECT_EQ(failed[0], "failed: non-finite EEG reached the mi decoder");
  }
  EXPECT_TRUE(failures_in(rows, 2).empty()) << out.trials_csv;
  EXPECT_EQ(trials_of(rows).size(), 3u);
  EXPECT_EQ(out.events.select("failure", "bci").size(), 2u);
  expect_sound_output(out);
}

TEST(NumericalFaults, ASingularCalibrationFailsTheSubjectWithItsReasonAndTheNextSubjectRuns) {
  // Subject 0's calibration recording has P4 wired to C4 (a duplicated channel): the MI CSP's
  // C_a + C_b is singular. Subject 1 is sound and runs its trials. Each of the MI decoders the
  // loop can use: the paper's MPCSP + RBF SVM, CSP + LDA, and (a NaN in the recording instead) the
  // Riemannian tangent space, whose covariances then are not finite.
  struct Case {
    const char* source;
    bool nan;
    const char* reason;
  };
  for (const Case& c : {Case{"real", false, "mi decoder: mpcsp: C_a + C_b is singular"}, Case{"reference", false, "mi decoder: csp: C_a + C_b is singular"},
                        Case{"strongest", true, "mi decoder: "}}) {
    SCOPED_TRACE(c.source);
    const auto sc = load("rakshit2020_mi_only.yaml", {"subjects.count=2", "task.trials=1", "arm.kind=none", "calibration.repetitions=7",
                                                      std::string("online.source=") + c.source, "online.cache=false"});
    run::ClosedLoopFaults faults;
    faults.calibration = [&c](std::uint64_t subject, run::CalibrationRecording& rec) {
      if (subject != 0) return;
      const auto row = [&](const std::string& name) {
        return static_cast<Eigen::Index>(std::find(rec.channels.begin(), rec.channels.end(), name) - rec.channels.begin());
      };
      if (c.nan) {
        rec.data(row("C3"), rec.data.cols() / 2) = std::numeric_limits<double>::quiet_NaN();
      } else {
        rec.data.row(row("P4")) = rec.data.row(row("C4"));
      }
    };
    const auto out = run::run_closed_loop(sc, {}, faults);
    const auto& m = out.metrics;
    ASSERT_TRUE(m.contains("calibrations_failed")) << m.dump(1);
    EXPECT_EQ(m["calibrations_failed"].get<int>(), 1);
    const std::string reason = m["per_subject"][0]["calibration_failed"].get<std::string>();
    std::printf("[%s] subject 0: %s\n", c.source, reason.c_str());
    EXPECT_EQ(reason.rfind(c.reason, 0), 0u) << reason;
    EXPECT_EQ(m["per_subject"][0]["control"]["movements"].get<int>(), 0);
    EXPECT_TRUE(m["per_subject"][0]["control"]["success_pct"].is_null());  // no movement: no rate
    EXPECT_FALSE(m["per_subject"][1].contains("calibration_failed"));
    EXPECT_GE(m["per_subject"][1]["control"]["movements"].get<int>(), 1);
    for (const Row& r : rows_of(out.trials_csv)) EXPECT_EQ(r.subject, 1) << r.status;
    EXPECT_EQ(out.events.select("failure", "calibration").size(), 1u);
    EXPECT_NE(out.summary.find("calibration failed, no trials: subject 0: " + reason), std::string::npos) << out.summary;
    expect_sound_output(out);
  }
}

TEST(NumericalFaults, AMontageThatAverageReferencesTheMiChannelsAwayFailsEveryCalibrationAndTheRunEnds) {
  // A scenario can reach a singular covariance by itself: recorded on the MI decoder's six
  // electrodes only, the common average reference leaves them summing to zero (rank 5 of 6).
  // Every subject's calibration fails with the CSP's reason; the run ends normally with no
  // movement, every figure null or a count.
  const auto sc = load("rakshit2020_mi_only.yaml", {"subjects.count=2", "task.trials=1", "arm.kind=none", "calibration.repetitions=7",
                                                    "online.source=reference", "online.cache=false", "eeg.channels=[C3, C4, Cz, P3, P4, Pz]"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("calibrations_failed")) << m.dump(1);
  EXPECT_EQ(m["calibrations_failed"].get<int>(), 2);
  for (int k : {0, 1}) EXPECT_EQ(m["per_subject"][k]["calibration_failed"].get<std::string>().rfind("mi decoder: csp: C_a + C_b is singular", 0), 0u);
  EXPECT_EQ(m["control"]["movements"].get<int>(), 0);
  EXPECT_TRUE(m["control"]["success_pct"].is_null());
  EXPECT_TRUE(rows_of(out.trials_csv).empty());
  expect_sound_output(out);
}

TEST(NumericalFaults, ASoundRunHasNoCalibrationFailureKeys) {
  // The keys appear only when a calibration failed, so the metrics of every sound run (and the
  // regression baselines that compare each leaf) are as before.
  const auto out = run::execute(run::rakshit2020_experiments(), load("rakshit2020_proposed.yaml", perfect({"task.trials=1", "arm.kind=none"})));
  EXPECT_FALSE(out.metrics.contains("calibrations_failed"));
  for (const auto& s : out.metrics["per_subject"]) EXPECT_FALSE(s.contains("calibration_failed"));
  EXPECT_TRUE(out.metrics["control"]["success_pct"].is_number());
  // The check of the other tests can fail: a NaN or an infinity deep in a tree is found.
  EXPECT_EQ(non_finite_numbers(nlohmann::ordered_json{{"a", {{"b", std::nan("")}}}, {"c", {1.0, HUGE_VAL}}}), 2);
}
