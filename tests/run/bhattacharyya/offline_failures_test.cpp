// Issue 17, numerical faults in paper 3's offline evaluation (engine/run/bhattacharyya/
// offline_experiment): a subject whose evaluation throws fails alone, with its reason; the other
// subjects' figures are those of a run without the fault, the means and the Friedman test are
// over them only, metrics.json holds no NaN or infinity, and the run completes. The faults are
// injected into the subject's training features through run::bhattacharyya::TrainingFeaturesFault
// (no scenario reaches them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/bhattacharyya/offline_experiment.hpp"
#include "engine/scenario/scenario.hpp"
#include "models/ml/friedman_test.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

using run_test::non_finite_numbers;
using nlohmann::ordered_json;

const std::vector<std::string> kClassifiers{"gaussian_nb", "knn", "lda"};

// Three subjects, one session of 24 trials, 3 folds, three classifiers: small, and with one
// subject failed the Friedman test still has two rows.
scenario::Scenario small() {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/bhattacharyya_offline.yaml",
                                 {"subjects.count=3", "protocol.sessions=1", "protocol.trials_per_session=24", "offline.folds=3",
                                  "offline.classifiers=[gaussian_nb,knn,lda]"});
}

// Dead electrodes for subject `which`: every feature 0, so LDA's within-class scatter has rank 0.
run::bhattacharyya::TrainingFeaturesFault dead_features(std::uint64_t which) {
  return [which](std::uint64_t subject, run::bhattacharyya::TrainingFeatures& f) {
    if (subject == which) f.x.setZero();
  };
}

struct Row {
  int subject = 0;
  std::string classifier;
  double rank = 0;
};
std::vector<Row> rows_of(const std::string& csv) {
  std::vector<Row> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header: subject, classifier, ..., rank (the 8th)
  while (std::getline(lines, line)) {
    std::vector<std::string> cells(1);
    for (char c : line) {
      if (c == ',') {
        cells.emplace_back();
      } else {
        cells.back() += c;
      }
    }
    rows.push_back({std::stoi(cells.at(0)), cells.at(1), std::stod(cells.at(7))});
  }
  return rows;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace

TEST(BhattacharyyaOfflineFailures, AFailedSubjectIsLeftOutOfTheMeansAndTheFriedmanTest) {
  const scenario::Scenario sc = small();
  const run::ExperimentOutput sound = run::bhattacharyya::run_offline_evaluation(sc, {});
  const run::ExperimentOutput out = run::bhattacharyya::run_offline_evaluation(sc, {}, dead_features(1));
  const auto& m = out.metrics;

  const std::string reason = run_test::only_failure_reason(m, 1);
  ASSERT_FALSE(reason.empty());
  std::printf("subject 1: %s\n", reason.c_str());
  EXPECT_EQ(reason, "Lda: within-class scatter has rank 0");

  // Per classifier: subject 1 null, subjects 0 and 2 as in the sound run, the mean theirs.
  Eigen::MatrixXd survivors(2, static_cast<Eigen::Index>(kClassifiers.size()));
  for (std::size_t j = 0; j < kClassifiers.size(); ++j) {
    SCOPED_TRACE(kClassifiers[j]);
    const auto& c = m["classifiers"][kClassifiers[j]];
    const auto& per = c["per_subject_accuracy_pct"];
    const auto& sound_per = sound.metrics["classifiers"][kClassifiers[j]]["per_subject_accuracy_pct"];
    ASSERT_EQ(per.size(), 3u);
    EXPECT_TRUE(per[1].is_null());
    EXPECT_EQ(per[0].get<double>(), sound_per[0].get<double>());
    EXPECT_EQ(per[2].get<double>(), sound_per[2].get<double>());
    EXPECT_DOUBLE_EQ(c["accuracy_pct"].get<double>(), mean_of({per[0].get<double>(), per[2].get<double>()}));
    EXPECT_DOUBLE_EQ(c["accuracy_sd_over_subjects"].get<double>(), std::abs(per[0].get<double>() - per[2].get<double>()) / std::sqrt(2.0));
    survivors(0, static_cast<Eigen::Index>(j)) = per[0].get<double>();
    survivors(1, static_cast<Eigen::Index>(j)) = per[2].get<double>();
  }
  // The Friedman test of the two subjects evaluated, and their ranks in trials.csv.
  const ml::FriedmanResult expected = ml::friedman_test(survivors);
  EXPECT_EQ(m["friedman"]["n"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(m["friedman"]["statistic"].get<double>(), expected.statistic);
  EXPECT_DOUBLE_EQ(m["friedman"]["p_value"].get<double>(), expected.p_value);
  for (std::size_t j = 0; j < kClassifiers.size(); ++j)
    EXPECT_DOUBLE_EQ(m["classifiers"][kClassifiers[j]]["mean_rank"].get<double>(), expected.average_ranks(static_cast<Eigen::Index>(j)));
  const std::vector<Row> rows = rows_of(out.trials_csv);
  ASSERT_EQ(rows.size(), 2 * kClassifiers.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].subject, i < kClassifiers.size() ? 0 : 2);  // the subject's own index, not its row
    EXPECT_EQ(rows[i].rank, expected.ranks(static_cast<Eigen::Index>(i / kClassifiers.size()), static_cast<Eigen::Index>(i % kClassifiers.size())));
  }

  ASSERT_EQ(out.events.select("failure", "evaluation").size(), 1u);
  EXPECT_NE(out.summary.find("  failed: subject 1: " + reason + "\n"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(BhattacharyyaOfflineFailures, NonFiniteFeaturesAreRefusedWithTheirPlace) {
  const run::ExperimentOutput out = run::bhattacharyya::run_offline_evaluation(small(), {}, [](std::uint64_t subject, run::bhattacharyya::TrainingFeatures& f) {
    if (subject == 0) f.x(5, 1) = std::numeric_limits<double>::quiet_NaN();
  });
  const auto& m = out.metrics;
  const std::string reason = run_test::only_failure_reason(m, 0);
  ASSERT_FALSE(reason.empty());
  std::printf("subject 0: %s\n", reason.c_str());
  EXPECT_EQ(reason.rfind("non-finite feature 1 of window 5 (trial ", 0), 0u) << reason;
  EXPECT_TRUE(m["classifiers"]["lda"]["per_subject_accuracy_pct"][0].is_null());
  EXPECT_EQ(m["friedman"]["n"].get<int>(), 2);
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(BhattacharyyaOfflineFailures, EverySubjectFailingGivesNullFiguresAndNoTest) {
  const run::ExperimentOutput out =
      run::bhattacharyya::run_offline_evaluation(small(), {}, [](std::uint64_t, run::bhattacharyya::TrainingFeatures& f) { f.x.setZero(); });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  EXPECT_EQ(m["subjects_failed"].size(), 3u);
  for (const std::string& name : kClassifiers) {
    SCOPED_TRACE(name);
    const auto& c = m["classifiers"][name];
    for (const char* key : {"accuracy_pct", "accuracy_sd_over_subjects", "mean_rank", "kappa", "with_rest_accuracy_pct", "level1_accuracy_pct",
                            "trial_vote_accuracy_pct"})
      EXPECT_TRUE(c[key].is_null()) << key;
    ASSERT_EQ(c["per_subject_accuracy_pct"].size(), 3u);
    for (const auto& v : c["per_subject_accuracy_pct"]) EXPECT_TRUE(v.is_null());
  }
  EXPECT_TRUE(m["best_classifier"].is_null());
  EXPECT_EQ(m["friedman"]["n"].get<int>(), 0);
  for (const char* key : {"statistic", "tie_corrected_statistic", "critical_value", "p_value", "reject_null"}) EXPECT_TRUE(m["friedman"][key].is_null()) << key;
  EXPECT_TRUE(rows_of(out.trials_csv).empty());
  EXPECT_EQ(out.events.select("failure", "evaluation").size(), 3u);
  EXPECT_NE(out.summary.find("Friedman (eq. 14): no subject evaluated, no test"), std::string::npos) << out.summary;
  EXPECT_NE(out.summary.find("  failed: subject 2: Lda: within-class scatter has rank 0\n"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(BhattacharyyaOfflineFailures, ASoundRunHasNoFailureKeysEventsOrLines) {
  const run::ExperimentOutput out = run::bhattacharyya::run_offline_evaluation(small(), {}, {});
  EXPECT_FALSE(out.metrics.contains("subjects_failed"));
  EXPECT_TRUE(out.events.select("failure", "evaluation").empty());
  EXPECT_EQ(out.summary.find("failed"), std::string::npos) << out.summary;
  EXPECT_EQ(out.metrics["friedman"]["n"].get<int>(), 3);
  EXPECT_EQ(rows_of(out.trials_csv).size(), 3 * kClassifiers.size());
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
}
