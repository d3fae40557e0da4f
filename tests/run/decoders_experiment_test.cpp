// The decoders experiment (bcisim evaluate) on a small configuration: the metrics it promises
// exist, are in range, and are reproducible. Accuracy figures are measured by the full scenario
// (scenarios/rakshit2020_decoders.yaml), not asserted here.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "engine/run/rakshit2020/decoders_experiment.hpp"
#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/csv.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {
scenario::Scenario small(const std::vector<std::string>& extra) {
  std::vector<std::string> sets{"subjects.count=2", "calibration.repetitions=7", "evaluation.k_folds=0",
                                "evaluation.compare_classifiers=false", "evaluation.compare_csp=false",
                                "evaluation.compare_reference=false"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_decoders.yaml", sets);
}
}  // namespace

TEST(DecodersExperiment, ReportsEveryMetricPerDecoderAndSubject) {
  const run::ExperimentOutput out = run::execute(run::rakshit2020_experiments(), small({}));
  for (const char* key : {"ssvep", "mi", "p300"}) {
    ASSERT_TRUE(out.metrics.contains(key)) << key;
    const auto& f = out.metrics[key];
    for (const char* m : {"ca", "tpr", "fpr", "kappa", "time_s"}) ASSERT_TRUE(f.contains(m)) << key << "." << m;
    EXPECT_GE(f["ca"].get<double>(), 0.0);
    EXPECT_LE(f["ca"].get<double>(), 100.0);
    EXPECT_GE(f["tpr"].get<double>(), 0.0);
    EXPECT_LE(f["fpr"].get<double>(), 1.0);
    EXPECT_EQ(f["per_subject"].size(), 2u);
    EXPECT_EQ(f["per_subject"][0]["fold_ca"].size(), 7u);
  }
  EXPECT_DOUBLE_EQ(out.metrics["ssvep"]["time_s"].get<double>(), 0.091);  // Table V, modelled
  EXPECT_EQ(std::count(out.trials_csv.begin(), out.trials_csv.end(), '\n'), 1 + 3 * 2);
}

TEST(DecodersExperiment, SameSeedSameMetrics) {
  const auto a = run::execute(run::rakshit2020_experiments(), small({"evaluation.decoders=[p300]"}));
  const auto b = run::execute(run::rakshit2020_experiments(), small({"evaluation.decoders=[p300]"}));
  EXPECT_EQ(a.metrics.dump(), b.metrics.dump());
  EXPECT_EQ(a.trials_csv, b.trials_csv);
}

TEST(DecodersExperiment, ClassifierComparisonGivesRanksAndFriedman) {
  const auto out = run::execute(run::rakshit2020_experiments(), small({"evaluation.decoders=[p300]", "evaluation.compare_classifiers=true"}));
  const auto& t = out.metrics["p300"]["classifier_comparison"];
  EXPECT_EQ(t["classifiers"].size(), 5u);
  double rank_total = 0;
  for (const auto& r : t["rank_sums"]) rank_total += r.get<double>();
  EXPECT_DOUBLE_EQ(rank_total, 2 * (1 + 2 + 3 + 4 + 5));  // N k (k+1) / 2
  EXPECT_NEAR(t["critical_value"].get<double>(), 9.4877, 1e-3);
  EXPECT_NE(out.summary.find("Table XVI"), std::string::npos);
}

TEST(DecodersExperiment, ReferenceMethodsAreEvaluatedOnTheSameEpochs) {
  // The field-standard methods of each family, in metrics.json (mean and per subject), trials.csv
  // and the printed table, beside the paper pipeline's CA: SSVEP CCA, FBCCA and TRCA, MI CSP + LDA,
  // MDM and the tangent space, P300 the ERP waveform, xDAWN and xDAWN covariances (the nine
  // electrodes are recorded).
  const auto out = run::execute(run::rakshit2020_experiments(), small({"evaluation.compare_reference=true"}));
  const std::pair<const char*, std::vector<const char*>> expected[] = {
      {"ssvep", {"CCA (3 harmonics) + LDA", "FBCCA (5 sub-bands) + LDA", "TRCA (ensemble, 5 sub-bands) + LDA"}},
      {"mi", {"CSP + LDA, whole window", "Riemannian MDM", "Tangent space + LR"}},
      {"p300", {"ERP waveform + shrinkage LDA", "xDAWN + shrinkage LDA", "xDAWN covariances + TS + LR"}}};
  std::size_t methods = 0;
  for (const auto& [key, names] : expected) {
    const auto& refs = out.metrics[key]["reference"];
    ASSERT_EQ(refs.size(), names.size()) << key;
    for (std::size_t r = 0; r < names.size(); ++r) {
      const std::string method = names[r];
      ++methods;
      EXPECT_EQ(refs[r]["method"].get<std::string>(), method);
      for (const char* m : {"ca", "kappa", "tpr", "fpr", "ca_sd_over_subjects"}) EXPECT_TRUE(refs[r].contains(m)) << key << "." << m;
      EXPECT_GE(refs[r]["ca"].get<double>(), 0.0);
      EXPECT_LE(refs[r]["ca"].get<double>(), 100.0);
      const auto& per_subject = out.metrics[key]["per_subject"];
      ASSERT_EQ(per_subject.size(), 2u);
      EXPECT_TRUE(per_subject[1]["reference"].contains(method)) << key << ": " << method;
      // The evaluation's name is one CSV field, quoted when it holds a comma (the MI reference's does).
      EXPECT_NE(out.trials_csv.find(std::string(key) + "," + run::csv_field(std::string("reference:") + method) + ","), std::string::npos)
          << key << ": " << method;
      EXPECT_NE(out.summary.find(method), std::string::npos) << key << ": " << method;
    }
  }
  // 2 subjects x (3 paper pipelines + every reference) rows, each with the header's fields.
  EXPECT_EQ(methods, 9u);
  EXPECT_EQ(std::count(out.trials_csv.begin(), out.trials_csv.end(), '\n'), static_cast<std::ptrdiff_t>(1 + 2 * (3 + methods)));
  const run::CsvTable table = run::parse_csv(out.trials_csv, "trials.csv");
  EXPECT_EQ(table.rows.size(), 2u * (3u + methods));
  EXPECT_NE(out.summary.find("NOT the paper's"), std::string::npos);
}

TEST(DecodersExperiment, TheErrpIsEvaluatedWithItsReferencesAndNoPaperFigure) {
  // evaluation.decoders: [errp] (the MI+ErrP baseline's decoder, when the crossings elicit an
  // ErrP and FCz is recorded): its AAR pipeline and the P300 family's methods on the ErrP band;
  // the paper has no figure for it (null, "n/a"), and no classifier table (Table XVI is the P300's).
  const auto out = run::execute(run::rakshit2020_experiments(),
                                small({"evaluation.decoders=[errp]", "evaluation.compare_reference=true", "evaluation.compare_classifiers=true",
                                       "eeg.channels=[Fz, FCz, C3, C4, Cz, P3, P4, Pz, O1, O2]", "person.crossing_erps=[p300, errp]"}));
  ASSERT_TRUE(out.metrics.contains("errp"));
  const auto& f = out.metrics["errp"];
  EXPECT_TRUE(f["paper_ca"].is_null());
  EXPECT_FALSE(f.contains("classifier_comparison"));
  const std::vector<std::string> names{"ERP waveform + shrinkage LDA", "xDAWN + shrinkage LDA", "xDAWN covariances + TS + LR"};
  ASSERT_EQ(f["reference"].size(), names.size());
  for (std::size_t r = 0; r < names.size(); ++r) {
    EXPECT_EQ(f["reference"][r]["method"].get<std::string>(), names[r]);
    EXPECT_GE(f["reference"][r]["ca"].get<double>(), 0.0);
    EXPECT_LE(f["reference"][r]["ca"].get<double>(), 100.0);
  }
  EXPECT_NE(out.summary.find("  errp     xDAWN + shrinkage LDA"), std::string::npos) << out.summary;
  EXPECT_NE(out.summary.find("( n/a)"), std::string::npos) << out.summary;
  EXPECT_EQ(out.summary.find("Table XVI"), std::string::npos) << out.summary;
  // Without FCz the xDAWN methods are not offered (the waveform reference runs on Fz FCz Cz, so
  // FCz stays recorded here; without the parietal sites the xDAWN methods drop out).
  const auto few = run::execute(run::rakshit2020_experiments(),
                                small({"evaluation.decoders=[errp]", "evaluation.compare_reference=true", "eeg.channels=[Fz, FCz, Cz, O1, O2]",
                                       "person.crossing_erps=[p300, errp]"}));
  ASSERT_EQ(few.metrics["errp"]["reference"].size(), 1u);
  EXPECT_EQ(few.metrics["errp"]["reference"][0]["method"].get<std::string>(), names[0]);
}

namespace {

// Subject 0's calibration recording has P4 wired to C4 (a duplicated channel), so the MI CSP's
// C_a + C_b is singular on it; the other subjects' recordings are untouched.
void duplicate_p4_in_subject_0(std::uint64_t subject, run::CalibrationRecording& rec) {
  if (subject != 0) return;
  const auto row = [&](const std::string& name) {
    return static_cast<Eigen::Index>(std::find(rec.channels.begin(), rec.channels.end(), name) - rec.channels.begin());
  };
  rec.data.row(row("P4")) = rec.data.row(row("C4"));
}

}  // namespace

TEST(DecodersExperiment, ASubjectWhoseDecoderCannotBeTrainedFailsForThatFamilyAndTheOthersAreEvaluatedAsWithoutIt) {
  // Issue 17: the subject fails for the MI family with its reason and the evaluation goes on;
  // the MI figures are the other subjects' (as in a run without the fault), Friedman ranks them
  // alone; the P300 family is evaluated on every subject (subject 0's figures differ, the common
  // average reference seeing the duplicated channel; the others' are the sound run's).
  const auto sc = small({"subjects.count=3", "evaluation.decoders=[mi, p300]", "evaluation.compare_classifiers=true"});
  const auto sound = run::run_decoders_evaluation(sc, {});
  const auto out = run::run_decoders_evaluation(sc, {}, duplicate_p4_in_subject_0);
  const auto& m = out.metrics;
  const std::string reason = run_test::only_failure_reason(m, 0);
  ASSERT_FALSE(reason.empty());
  std::printf("subject 0: %s\n", reason.c_str());
  EXPECT_EQ(reason.rfind("mi decoder: ", 0), 0u) << reason;
  EXPECT_NE(reason.find("singular"), std::string::npos) << reason;
  const auto& mi = m["mi"];
  ASSERT_EQ(mi["subjects_failed"], m["subjects_failed"]);
  ASSERT_EQ(mi["per_subject"].size(), 3u);
  EXPECT_EQ(mi["per_subject"][0], (nlohmann::ordered_json{{"subject", 0}, {"failed", reason}}));
  // The survivors' figures are those of the sound run, and the means are over them.
  for (int k : {1, 2}) EXPECT_EQ(mi["per_subject"][k], sound.metrics["mi"]["per_subject"][k]) << k;
  const double survivors = (mi["per_subject"][1]["ca"].get<double>() + mi["per_subject"][2]["ca"].get<double>()) / 2.0;
  EXPECT_DOUBLE_EQ(mi["ca"].get<double>(), survivors);
  EXPECT_NE(mi["ca"].get<double>(), sound.metrics["mi"]["ca"].get<double>());
  // Friedman's test over the 2 evaluated subjects: rank sums total N k (k + 1) / 2.
  const auto& table = mi["classifier_comparison"];
  const double k = static_cast<double>(table["classifiers"].size());
  double rank_total = 0;
  for (const auto& r : table["rank_sums"]) rank_total += r.get<double>();
  EXPECT_DOUBLE_EQ(rank_total, 2 * k * (k + 1) / 2);
  ASSERT_EQ(m["p300"]["per_subject"].size(), 3u);
  EXPECT_FALSE(m["p300"]["per_subject"][0].contains("failed"));
  for (int k : {1, 2}) EXPECT_EQ(m["p300"]["per_subject"][k], sound.metrics["p300"]["per_subject"][k]) << k;
  EXPECT_FALSE(m["p300"].contains("subjects_failed"));
  EXPECT_TRUE(m["p300"].contains("classifier_comparison"));
  // No MI row of subject 0 in trials.csv; every other row as in the sound run.
  EXPECT_EQ(out.trials_csv.find("\n0,mi,"), std::string::npos) << out.trials_csv;
  EXPECT_NE(out.trials_csv.find("\n0,p300,"), std::string::npos);
  EXPECT_NE(out.trials_csv.find("\n1,mi,"), std::string::npos);
  const auto failures = out.events.select("failure", "evaluation");
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(std::get<std::string>(*failures[0]->field("of")), "mi");
  EXPECT_EQ(std::get<std::string>(*failures[0]->field("reason")), reason);
  EXPECT_NE(out.summary.find("  failed: subject 0: " + reason + "\n"), std::string::npos) << out.summary;
  EXPECT_NE(out.summary.find("Table XV"), std::string::npos) << out.summary;  // the MI classifiers, over s1 and s2
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
  // A sound run has no failure keys (the regression baselines compare every leaf).
  EXPECT_FALSE(sound.metrics.contains("subjects_failed"));
  EXPECT_FALSE(sound.metrics["mi"].contains("subjects_failed"));
  EXPECT_TRUE(sound.events.select("failure", "evaluation").empty());
}

TEST(DecodersExperiment, AMontageOnWhichNoSubjectsMiDecoderTrainsGivesNullFiguresAndNoTable) {
  // A scenario reaches a singular covariance by itself: recorded on the MI decoder's six
  // electrodes only, the common average reference leaves them summing to zero (rank 5 of 6).
  // Every subject fails; the figures are null (never 0, never NaN), there is no Friedman test or
  // classifier table, and the run ends normally.
  const auto out = run::execute(run::rakshit2020_experiments(),
                                small({"evaluation.decoders=[mi]", "evaluation.compare_classifiers=true", "evaluation.compare_csp=true",
                                       "evaluation.compare_reference=true", "eeg.channels=[C3, C4, Cz, P3, P4, Pz]"}));
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  ASSERT_EQ(m["subjects_failed"].size(), 2u);
  for (int s : {0, 1}) {
    EXPECT_EQ(m["subjects_failed"][s]["subject"].get<int>(), s);
    EXPECT_EQ(m["subjects_failed"][s]["reason"].get<std::string>().rfind("mi decoder: ", 0), 0u) << m["subjects_failed"][s];
    EXPECT_TRUE(m["mi"]["per_subject"][s].contains("failed"));
  }
  for (const char* key : {"ca", "ca_sd_over_subjects", "ca_fold_sd", "tpr", "fpr", "kappa"}) EXPECT_TRUE(m["mi"][key].is_null()) << key;
  for (const auto& v : m["mi"]["csp_variants"]) EXPECT_TRUE(v["ca"].is_null()) << v;
  for (const auto& r : m["mi"]["reference"]) EXPECT_TRUE(r["ca"].is_null()) << r;
  EXPECT_FALSE(m["mi"].contains("classifier_comparison"));
  EXPECT_EQ(std::count(out.trials_csv.begin(), out.trials_csv.end(), '\n'), 1);  // the header only
  EXPECT_NE(out.summary.find("mi: no figure, every subject failed"), std::string::npos) << out.summary;
  EXPECT_EQ(out.summary.find("Table XV"), std::string::npos) << out.summary;
  EXPECT_EQ(out.events.select("failure", "evaluation").size(), 2u);
  EXPECT_EQ(run_test::non_finite_numbers(m), 0) << m.dump(1);
}
