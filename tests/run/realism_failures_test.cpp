// Issue 17, numerical faults in the realism benchmarks (engine/run/realism/realism_experiment): a
// (benchmark, subject) session whose evaluation throws fails alone, with its reason; the other
// sessions' figures are those of a run without the fault, the statistics are over them only,
// metrics.json holds no NaN or infinity, and the run completes. The faults are injected into the
// session through run::realism::BenchmarkSessionFault (no scenario reaches them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/parallel.hpp"
#include "engine/run/realism/realism_experiment.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

using run_test::non_finite_numbers;
using nlohmann::ordered_json;
using run::realism::Benchmark;

// Three subjects under the MI benchmark (CSP + LDA, MDM, tangent space + LR) and, small, the
// Kalunga SSVEP one; the other two benchmarks off.
scenario::Scenario small() {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/realism.yaml",
                                 {"subjects.count=3", "realism.kalunga2016_ssvep.trials_per_class=4", "realism.kalunga2016_ssvep.windows=[1]",
                                  "realism.ha2021_ssvep.enabled=false", "realism.bnci2014_001_mi.trials_per_class=12",
                                  "realism.bnci2014_001_mi.folds=3", "realism.bnci2014_009_p300.enabled=false"});
}

Eigen::Index row_of(const run::realism::BenchmarkSession& s, const std::string& name) {
  return static_cast<Eigen::Index>(std::find(s.protocol.channels.begin(), s.protocol.channels.end(), name) - s.protocol.channels.begin());
}

// Subject `which`'s MI recording with C4 wired to C3: without re-referencing, the covariance of
// its epochs is singular and the CSP cannot whiten it.
run::realism::BenchmarkSessionFault duplicated_channel(std::uint64_t which) {
  return [which](std::uint64_t subject, run::realism::BenchmarkSession& s) {
    if (subject == which && s.protocol.benchmark == Benchmark::kBnci2014001Mi) s.data.row(row_of(s, "C4")) = s.data.row(row_of(s, "C3"));
  };
}

struct Row {
  std::string benchmark;
  int subject = 0;
};
std::vector<Row> rows_of(const std::string& csv) {
  std::vector<Row> rows;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // header: benchmark,method,condition_s,metric,subject,value (no comma in these methods' names)
  while (std::getline(lines, line)) {
    std::vector<std::string> cells(1);
    for (char c : line) {
      if (c == ',') {
        cells.emplace_back();
      } else {
        cells.back() += c;
      }
    }
    rows.push_back({cells.at(0), std::stoi(cells.at(4))});
  }
  return rows;
}

// Every figure of a benchmark: (method.condition.metric, its object).
std::vector<std::pair<std::string, ordered_json>> figures_of(const ordered_json& m, const std::string& benchmark) {
  std::vector<std::pair<std::string, ordered_json>> out;
  for (const auto& [method, conditions] : m["benchmarks"][benchmark]["figures"].items())
    for (const auto& [condition, metrics] : conditions.items())
      for (const auto& [metric, f] : metrics.items()) out.emplace_back(method + "." + condition + "." + metric, f);
  return out;
}

}  // namespace

TEST(RealismFailures, AFailedSessionIsLeftOutOfItsBenchmarkOnly) {
  const scenario::Scenario sc = small();
  const run::ExperimentOutput sound = run::realism::run_realism_benchmarks(sc, {});
  const run::ExperimentOutput out = run::realism::run_realism_benchmarks(sc, {}, duplicated_channel(1));
  const auto& m = out.metrics;

  const std::string reason = run_test::only_failure_reason(m, 1);
  ASSERT_FALSE(reason.empty());
  EXPECT_EQ(m["subjects_failed"][0]["benchmark"].get<std::string>(), "bnci2014_001_mi");
  std::printf("bnci2014_001_mi, subject 1: %s\n", reason.c_str());
  EXPECT_EQ(reason.rfind("csp: C_a + C_b is singular", 0), 0u) << reason;

  // The MI figures: subject 1 null, subjects 0 and 2 as in the sound run, the statistics theirs.
  const auto mi = figures_of(m, "bnci2014_001_mi");
  const auto sound_mi = figures_of(sound.metrics, "bnci2014_001_mi");
  ASSERT_EQ(mi.size(), 6u);  // 3 methods x (AUC, accuracy)
  ASSERT_EQ(sound_mi.size(), mi.size());
  for (std::size_t i = 0; i < mi.size(); ++i) {
    SCOPED_TRACE(mi[i].first);
    const ordered_json& f = mi[i].second;
    const ordered_json& s = sound_mi[i].second;
    ASSERT_EQ(mi[i].first, sound_mi[i].first);
    ASSERT_EQ(f["per_subject"].size(), 3u);
    EXPECT_TRUE(f["per_subject"][1].is_null());
    const double a = f["per_subject"][0].get<double>(), b = f["per_subject"][2].get<double>();
    EXPECT_EQ(a, s["per_subject"][0].get<double>());
    EXPECT_EQ(b, s["per_subject"][2].get<double>());
    EXPECT_DOUBLE_EQ(f["mean"].get<double>(), (a + b) / 2);
    EXPECT_DOUBLE_EQ(f["sd"].get<double>(), std::abs(a - b) / std::sqrt(2.0));
    EXPECT_EQ(f["min"].get<double>(), std::min(a, b));
    EXPECT_EQ(f["max"].get<double>(), std::max(a, b));
    if (f.contains("difference")) EXPECT_DOUBLE_EQ(f["difference"].get<double>(), f["mean"].get<double>() - f["published"]["mean"].get<double>());
  }
  // The SSVEP benchmark is untouched: subject 1's session there was sound.
  EXPECT_EQ(m["benchmarks"]["kalunga2016_ssvep"], sound.metrics["benchmarks"]["kalunga2016_ssvep"]);

  // trials.csv: no MI row of subject 1, every other row as in the sound run.
  for (const Row& r : rows_of(out.trials_csv)) EXPECT_FALSE(r.benchmark == "bnci2014_001_mi" && r.subject == 1);
  EXPECT_EQ(rows_of(out.trials_csv).size(), rows_of(sound.trials_csv).size() - mi.size());
  std::istringstream lines(out.trials_csv);
  for (std::string line; std::getline(lines, line);) EXPECT_NE(sound.trials_csv.find(line + "\n"), std::string::npos) << line;

  const auto events = out.events.select("failure", "evaluation");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_NE(out.summary.find("  failed: bnci2014_001_mi, subject 1: " + reason + "\n"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);

  // The same bytes on two threads (each session in its own slot, merged in order).
  run::set_worker_threads(2);
  const run::ExperimentOutput two = run::realism::run_realism_benchmarks(sc, {}, duplicated_channel(1));
  run::set_worker_threads(1);
  EXPECT_EQ(two.metrics.dump(), m.dump());
  EXPECT_EQ(two.trials_csv, out.trials_csv);
  EXPECT_EQ(two.summary, out.summary);
}

TEST(RealismFailures, ANonFiniteSessionIsRefusedWithItsPlace) {
  const run::ExperimentOutput out = run::realism::run_realism_benchmarks(small(), {}, [](std::uint64_t subject, run::realism::BenchmarkSession& s) {
    if (subject == 2 && s.protocol.benchmark == Benchmark::kKalunga2016Ssvep) s.data(row_of(s, "Oz"), 100) = std::numeric_limits<double>::quiet_NaN();
  });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  ASSERT_EQ(m["subjects_failed"].size(), 1u);
  EXPECT_EQ(m["subjects_failed"][0]["subject"].get<int>(), 2);
  EXPECT_EQ(m["subjects_failed"][0]["benchmark"].get<std::string>(), "kalunga2016_ssvep");
  EXPECT_EQ(m["subjects_failed"][0]["reason"].get<std::string>(), "non-finite EEG in the recording (channel Oz, sample 100)");
  for (const auto& [name, f] : figures_of(m, "kalunga2016_ssvep")) EXPECT_TRUE(f["per_subject"][2].is_null()) << name;
  for (const auto& [name, f] : figures_of(m, "bnci2014_001_mi")) EXPECT_TRUE(f["per_subject"][2].is_number()) << name;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(RealismFailures, ABenchmarkWhoseEverySessionFailedListsItsFiguresNull) {
  const run::ExperimentOutput out = run::realism::run_realism_benchmarks(small(), {}, [](std::uint64_t, run::realism::BenchmarkSession& s) {
    if (s.protocol.benchmark == Benchmark::kBnci2014001Mi) s.data.row(row_of(s, "C4")) = s.data.row(row_of(s, "C3"));
  });
  const auto& m = out.metrics;
  ASSERT_TRUE(m.contains("subjects_failed")) << m.dump(1);
  EXPECT_EQ(m["subjects_failed"].size(), 3u);
  const auto mi = figures_of(m, "bnci2014_001_mi");
  EXPECT_EQ(mi.size(), 6u);
  for (const auto& [name, f] : mi) {
    SCOPED_TRACE(name);
    for (const char* key : {"mean", "sd", "min", "max"}) EXPECT_TRUE(f[key].is_null()) << key;
    if (f.contains("published")) {
      EXPECT_TRUE(f["difference"].is_null());
      EXPECT_TRUE(f["verdict"].is_null());
    }
    ASSERT_EQ(f["per_subject"].size(), 3u);
    for (const auto& v : f["per_subject"]) EXPECT_TRUE(v.is_null());
  }
  for (const Row& r : rows_of(out.trials_csv)) EXPECT_NE(r.benchmark, "bnci2014_001_mi");
  EXPECT_EQ(out.events.select("failure", "evaluation").size(), 3u);
  EXPECT_NE(out.summary.find("no subject evaluated"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(m), 0) << m.dump(1);
}

TEST(RealismFailures, ASoundRunHasNoFailureKeysEventsOrLines) {
  const run::ExperimentOutput out = run::realism::run_realism_benchmarks(small(), {}, {});
  EXPECT_FALSE(out.metrics.contains("subjects_failed"));
  EXPECT_TRUE(out.events.select("failure", "evaluation").empty());
  EXPECT_EQ(out.summary.find("failed"), std::string::npos) << out.summary;
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
}
