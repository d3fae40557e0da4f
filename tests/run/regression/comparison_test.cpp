// One scenario's run against its baseline: verdicts per value, files by digest, failures, and the
// significance of moved means from trials.csv.
#include <gtest/gtest.h>

#include "engine/run/regression/comparison.hpp"
#include "models/ml/t_test.hpp"
#include "tests/run/regression/regression_test_support.hpp"

using namespace bcisim::run::regression;
using bcisim::regression_test::scratch;
using bcisim::regression_test::write;
namespace fs = std::filesystem;

namespace {

constexpr const char* kMetrics = R"({"control": {"ess_pct": {"mean": 20.0, "n": 4}, "success_pct": 40.0}, "name": "x"})";
// ess mean over the rows that did not fail: (10 + 30 + 20 + 20) / 4 = 20; success 2 of 5 -> 40 %.
constexpr const char* kTrials =
    "movement,status,ess_pct,success\n0,ok,10,1\n1,ok,30,0\n2,\"failed: limit 2.35 rad, joint 2\",500,0\n3,ok,20,1\n4,ok,20,0\n";

struct Dirs {
  fs::path run, baseline;
};

// A run directory and a baseline made from it (what --update writes).
Dirs make_dirs(const std::string& name, const std::string& metrics = kMetrics, const std::string& trials = kTrials) {
  const fs::path root = scratch("comparison_" + name);
  Dirs d{root / "run", root / "baseline"};
  write(d.run / "metrics.json", metrics);
  write(d.run / "trials.csv", trials);
  write(d.run / "events.jsonl", "{\"t_ns\":0}\n");
  write(d.run / "s00" / "eeg.edf", "EDF bytes");
  fs::create_directories(d.baseline);
  fs::copy_file(d.run / "metrics.json", d.baseline / "metrics.json");
  fs::copy_file(d.run / "trials.csv", d.baseline / "trials.csv");
  write(d.baseline / "files.sha256", format_digests(digest_run_files(d.run)));
  return d;
}

const ValueComparison& value(const ScenarioComparison& c, const std::string& path) {
  for (const ValueComparison& v : c.values)
    if (v.path == path) return v;
  throw std::runtime_error("no value " + path);
}

ToleranceRule rule(const std::string& metric, const std::string& scenario, double absolute, double relative, bool ignore = false) {
  ToleranceRule r;
  r.metric = metric;
  r.scenario = scenario;
  r.absolute = absolute;
  r.relative = relative;
  r.ignore = ignore;
  return r;
}

SignificanceRule ess_rule() {
  SignificanceRule r;
  r.metric = "control.ess_pct.mean";
  r.column = "ess_pct";
  r.where.push_back({.column = "status", .pattern = "failed*", .negate = true});
  return r;
}

}  // namespace

TEST(Comparison, AnUnchangedRunIsEqualEverywhere) {
  const Dirs d = make_dirs("equal");
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, {});
  EXPECT_TRUE(c.failure.empty()) << c.failure;
  EXPECT_FALSE(c.regressed());
  // 4 metric leaves + events.jsonl, s00/eeg.edf and trials.csv by digest.
  EXPECT_EQ(c.values.size(), 7u);
  EXPECT_EQ(c.count(Verdict::kEqual), 7u);
  EXPECT_EQ(value(c, "files/s00/eeg.edf").verdict, Verdict::kEqual);
}

TEST(Comparison, AMovedNumberIsARegressionUnlessARuleAllowsIt) {
  const Dirs d = make_dirs("moved");
  write(d.run / "metrics.json", R"({"control": {"ess_pct": {"mean": 20.5, "n": 4}, "success_pct": 40.0}, "name": "x"})");
  const ScenarioComparison exact = compare_with_baseline("s", d.run, d.baseline, {});
  EXPECT_EQ(value(exact, "control.ess_pct.mean").verdict, Verdict::kChanged);
  EXPECT_TRUE(value(exact, "control.ess_pct.mean").regression);
  EXPECT_EQ(exact.regressions(), 1u);

  Tolerances loose;
  loose.rules.push_back(rule("control.*.mean", "s", 0.0, 0.05));
  const ScenarioComparison within = compare_with_baseline("s", d.run, d.baseline, loose);
  EXPECT_EQ(value(within, "control.ess_pct.mean").verdict, Verdict::kWithinTolerance);
  EXPECT_FALSE(within.regressed());

  Tolerances tight;
  tight.rules.push_back(rule("control.*.mean", "s", 0.4, 0.0));
  EXPECT_TRUE(compare_with_baseline("s", d.run, d.baseline, tight).regressed());

  Tolerances other_scenario;
  other_scenario.rules.push_back(rule("**", "t", 0.0, 0.0, true));
  EXPECT_TRUE(compare_with_baseline("s", d.run, d.baseline, other_scenario).regressed());
  Tolerances ignore;
  ignore.rules.push_back(rule("**", "s", 0.0, 0.0, true));
  const ScenarioComparison ignored = compare_with_baseline("s", d.run, d.baseline, ignore);
  EXPECT_EQ(value(ignored, "control.ess_pct.mean").verdict, Verdict::kIgnored);
  EXPECT_FALSE(ignored.regressed());
}

TEST(Comparison, ANumberThatBecameNullIsARegressionEvenWithATolerance) {
  const Dirs d = make_dirs("nan");
  write(d.run / "metrics.json", R"({"control": {"ess_pct": {"mean": null, "n": 4}, "success_pct": 40.0}, "name": "x"})");
  Tolerances loose;
  loose.rules.push_back(rule("**", "*", 0.0, 1e9));
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, loose);
  const ValueComparison& v = value(c, "control.ess_pct.mean");
  EXPECT_EQ(v.verdict, Verdict::kChanged);
  EXPECT_TRUE(v.regression);
  EXPECT_NE(v.note.find("NaN"), std::string::npos);
}

TEST(Comparison, AddedAndRemovedValuesAreRegressions) {
  const Dirs d = make_dirs("added");
  write(d.run / "metrics.json", R"({"control": {"ess_pct": {"mean": 20.0}, "success_pct": 40.0, "new_metric": 1}, "name": "x"})");
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, {});
  EXPECT_EQ(value(c, "control.ess_pct.n").verdict, Verdict::kRemoved);
  EXPECT_EQ(value(c, "control.new_metric").verdict, Verdict::kAdded);
  EXPECT_EQ(c.regressions(), 2u);
}

TEST(Comparison, AChangedOrMissingFileIsARegression) {
  const Dirs d = make_dirs("files");
  write(d.run / "s00" / "eeg.edf", "EDF byteS");
  fs::remove(d.run / "events.jsonl");
  write(d.run / "trace.csv", "t\n");
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, {});
  EXPECT_EQ(value(c, "files/s00/eeg.edf").verdict, Verdict::kChanged);
  EXPECT_EQ(value(c, "files/events.jsonl").verdict, Verdict::kRemoved);
  EXPECT_EQ(value(c, "files/trace.csv").verdict, Verdict::kAdded);
  EXPECT_EQ(c.regressions(), 3u);
}

TEST(Comparison, NoBaselineOrNoMetricsIsAFailureNotAPass) {
  const Dirs d = make_dirs("missing");
  const ScenarioComparison none = compare_with_baseline("s", d.run, d.baseline / "absent", {});
  EXPECT_TRUE(none.missing_baseline);
  EXPECT_TRUE(none.regressed());
  fs::remove(d.run / "metrics.json");
  const ScenarioComparison no_metrics = compare_with_baseline("s", d.run, d.baseline, {});
  EXPECT_FALSE(no_metrics.missing_baseline);
  EXPECT_NE(no_metrics.failure.find("metrics.json"), std::string::npos);
  EXPECT_TRUE(no_metrics.regressed());
  write(d.run / "metrics.json", "{ not json");
  EXPECT_NE(compare_with_baseline("s", d.run, d.baseline, {}).failure.find("not valid JSON"), std::string::npos);
}

TEST(Comparison, SignificanceIsWelchOnTheTrialsRowsBehindTheMean) {
  const Dirs d = make_dirs("significance");
  // Now: the kept ess values 12, 28, 26, 14 (mean 20, the failed row left out) -> metric equal,
  // values moved; then a shifted sample.
  write(d.run / "trials.csv", "movement,status,ess_pct,success\n0,ok,12,1\n1,ok,28,0\n2,failed: x,900,0\n3,ok,26,1\n4,ok,14,0\n");
  Tolerances t;
  t.significance.push_back(ess_rule());
  SignificanceRule sr;
  sr.metric = "control.success_pct";
  sr.column = "success";
  sr.scale = 100.0;
  t.significance.push_back(sr);
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, t);
  ASSERT_EQ(c.significance.size(), 2u);
  const SignificanceComparison& ess = c.significance[0];
  EXPECT_EQ(ess.metric, "control.ess_pct.mean");
  EXPECT_EQ(ess.n_baseline, 4);
  EXPECT_EQ(ess.n_now, 4);
  const auto w = bcisim::ml::welch_t_test({10, 30, 20, 20}, {12, 28, 26, 14});
  EXPECT_EQ(ess.p_value, w.p_value);
  EXPECT_EQ(ess.verdict, NoiseVerdict::kInsideNoise);
  EXPECT_EQ(c.significance[1].n_baseline, 5);  // success over every row
  EXPECT_EQ(c.significance[1].verdict, NoiseVerdict::kInsideNoise);

  // A mean that moved far outside its noise.
  write(d.run / "metrics.json", R"({"control": {"ess_pct": {"mean": 80.0, "n": 4}, "success_pct": 40.0}, "name": "x"})");
  write(d.run / "trials.csv", "movement,status,ess_pct,success\n0,ok,79,1\n1,ok,81,0\n2,ok,80.5,1\n3,ok,79.5,0\n");
  const ScenarioComparison moved = compare_with_baseline("s", d.run, d.baseline, t);
  EXPECT_EQ(moved.significance[0].verdict, NoiseVerdict::kSignificant);
  EXPECT_LT(moved.significance[0].p_value, 0.01);
}

TEST(Comparison, ARuleWhoseRowsDoNotReproduceTheMetricIsNotTrusted) {
  const Dirs d = make_dirs("reproduce");
  Tolerances t;
  SignificanceRule no_filter = ess_rule();
  no_filter.where.clear();  // would average the failed row's 500 in
  t.significance.push_back(no_filter);
  SignificanceRule bad_column = ess_rule();
  bad_column.column = "ess";
  t.significance.push_back(bad_column);
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, t);
  ASSERT_EQ(c.significance.size(), 2u);
  EXPECT_EQ(c.significance[0].verdict, NoiseVerdict::kNotTestable);
  EXPECT_NE(c.significance[0].note.find("do not reproduce the metric"), std::string::npos);
  EXPECT_EQ(c.significance[1].verdict, NoiseVerdict::kNotTestable);
  EXPECT_NE(c.significance[1].note.find("no column 'ess'"), std::string::npos);
}

TEST(Comparison, DecideBySignificanceLetsAMoveInsideNoisePass) {
  const Dirs d = make_dirs("gate");
  write(d.run / "metrics.json", R"({"control": {"ess_pct": {"mean": 21.0, "n": 4}, "success_pct": 40.0}, "name": "x"})");
  write(d.run / "trials.csv", "movement,status,ess_pct,success\n0,ok,14,1\n1,ok,28,0\n2,ok,26,1\n3,ok,16,0\n");
  Tolerances t;
  t.rules.push_back(rule("files/trials.csv", "*", 0.0, 0.0, true));
  SignificanceRule gate = ess_rule();
  gate.decide = Decide::kSignificance;
  t.significance.push_back(gate);
  const ScenarioComparison c = compare_with_baseline("s", d.run, d.baseline, t);
  EXPECT_EQ(value(c, "control.ess_pct.mean").verdict, Verdict::kChanged);
  EXPECT_FALSE(value(c, "control.ess_pct.mean").regression);
  EXPECT_FALSE(c.regressed());
  t.significance[0].decide = Decide::kExact;
  EXPECT_TRUE(compare_with_baseline("s", d.run, d.baseline, t).regressed());
}

TEST(Comparison, DigestsRoundTripInSha256sumFormat) {
  const std::vector<std::pair<std::string, std::string>> digests = {{"a b.txt", std::string(64, 'a')}, {"s00/eeg.edf", std::string(64, '0')}};
  EXPECT_EQ(parse_digests(format_digests(digests), "f"), digests);
  EXPECT_THROW(parse_digests("xyz  file\n", "f"), std::runtime_error);
}
