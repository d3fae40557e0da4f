// The realism benchmarks (engine/run/realism, `bcisim evaluate scenarios/realism.yaml`) on a small
// configuration: every benchmark's protocol is what its dataset prescribes, each figure is in its
// range, is set beside its published figure, and the run is reproducible. The figures themselves
// are measured by the full scenario (README.md, "Realism"), not asserted here.
#include <gtest/gtest.h>

#include <sstream>

#include <set>
#include <string>

#include "engine/run/parallel.hpp"
#include "engine/run/realism/benchmark_sessions.hpp"
#include "engine/run/realism/experiments.hpp"
#include "engine/run/realism/realism_experiment.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/scenario_error.hpp"

using namespace bcisim;

namespace {

scenario::Scenario small(std::vector<std::string> extra = {}) {
  std::vector<std::string> sets{"subjects.count=2",
                                "realism.kalunga2016_ssvep.trials_per_class=4",
                                "realism.kalunga2016_ssvep.windows=[1, 4]",
                                "realism.ha2021_ssvep.trials_per_class=4",
                                "realism.ha2021_ssvep.windows=[3]",
                                "realism.bnci2014_001_mi.trials_per_class=20",
                                "realism.bnci2014_001_mi.folds=3",
                                "realism.bnci2014_009_p300.symbols=2",
                                "realism.bnci2014_009_p300.sequences=5",
                                "realism.bnci2014_009_p300.folds=3"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/realism.yaml", sets);
}

const run::ExperimentRegistry& registry() {
  static const run::ExperimentRegistry r = [] {
    run::ExperimentRegistry x;
    run::add_realism_experiments(x);
    return x;
  }();
  return r;
}

}  // namespace

TEST(RealismBenchmarks, SessionsFollowTheirDatasetsProtocols) {
  const scenario::Scenario sc = small();
  using run::realism::Benchmark;
  {
    const auto s = run::realism::simulate_benchmark_session(sc, Benchmark::kKalunga2016Ssvep, 0);
    EXPECT_EQ(s.protocol.channels.size(), 8u);
    EXPECT_EQ(s.protocol.fs_hz, 256);
    EXPECT_EQ(s.data.rows(), 8);
    // 4 repetitions of 3 LEDs and rest, each a 5 s trial followed by 3 s of rest.
    ASSERT_EQ(s.trials.size(), 16u);
    std::set<int> labels;
    for (const auto& t : s.trials) labels.insert(t.label);
    EXPECT_EQ(labels, (std::set<int>{0, 1, 2, 3}));
    EXPECT_GE(s.data.cols(), static_cast<Eigen::Index>((2.0 + 16 * 8.0) * 256) - 256 * 3);
  }
  {
    const auto s = run::realism::simulate_benchmark_session(sc, Benchmark::kBnci2014001Mi, 1);
    EXPECT_EQ(s.protocol.channels.size(), 22u);
    EXPECT_EQ(s.protocol.fs_hz, 250);
    ASSERT_EQ(s.trials.size(), 40u);
    int right = 0;
    for (const auto& t : s.trials) right += t.label;
    EXPECT_EQ(right, 20);
    // Trials 2 + 4 + 1.5 to 2.5 s apart.
    for (std::size_t i = 1; i < s.trials.size(); ++i) {
      const double gap = s.trials[i].onset.seconds() - s.trials[i - 1].onset.seconds();
      EXPECT_GE(gap, 7.5 - 1e-9);
      EXPECT_LE(gap, 8.5 + 1e-9);
    }
  }
  {
    const auto s = run::realism::simulate_benchmark_session(sc, Benchmark::kBnci2014009P300, 0);
    EXPECT_EQ(s.protocol.channels.size(), 16u);
    // 2 symbols x 5 sequences x 12 flashes, 2 targets in each sequence, 250 ms apart.
    ASSERT_EQ(s.trials.size(), 120u);
    int targets = 0;
    for (const auto& t : s.trials) targets += t.label;
    EXPECT_EQ(targets, 20);
    EXPECT_NEAR(s.trials[1].onset.seconds() - s.trials[0].onset.seconds(), 0.25, 1e-9);
    EXPECT_EQ(s.p300_elicited + s.p300_missed, 20);
  }
}

TEST(RealismBenchmarks, EveryFigureIsInRangeAndBesideItsPublishedOne) {
  const run::ExperimentOutput out = run::execute(registry(), small());
  const auto& b = out.metrics["benchmarks"];
  for (const char* key : {"kalunga2016_ssvep", "ha2021_ssvep", "bnci2014_001_mi", "bnci2014_009_p300"}) {
    ASSERT_TRUE(b.contains(key)) << key;
    ASSERT_FALSE(b[key]["figures"].empty()) << key;
    for (const auto& [method, conditions] : b[key]["figures"].items()) {
     for (const auto& [condition, metrics] : conditions.items()) {
      for (const auto& [metric, f] : metrics.items()) {
      EXPECT_TRUE(metric == "accuracy_pct" || metric == "auc_pct") << metric;
      EXPECT_EQ(f["per_subject"].size(), 2u);
      EXPECT_GE(f["min"].get<double>(), 0.0);
      EXPECT_LE(f["max"].get<double>(), 100.0);
      EXPECT_LE(f["min"].get<double>(), f["mean"].get<double>());
      EXPECT_GE(f["max"].get<double>(), f["mean"].get<double>());
      if (f.contains("published")) {
        EXPECT_DOUBLE_EQ(f["difference"].get<double>(), f["mean"].get<double>() - f["published"]["mean"].get<double>());
      }
      }
     }
    }
  }
  // Every published figure bcisim has a method for is matched by the figure of that method.
  std::size_t matched = 0;
  for (const auto& a : run::realism::published_anchors()) {
    if (a.ours.empty()) continue;
    const std::string condition = a.condition > 0 ? "window_" + std::to_string(static_cast<int>(a.condition)) + "s" : "all";
    const auto& figures = b[a.benchmark]["figures"];
    const bool found = figures.contains(a.ours) && figures[a.ours].contains(condition) && figures[a.ours][condition].contains(a.metric) &&
                       figures[a.ours][condition][a.metric]["published"]["source"] == a.source;
    // The Kalunga anchor is at 4 s and the small configuration evaluates 1 and 4 s; Ha's at 3 s.
    if (a.benchmark == "ha2021_ssvep" && a.condition != 3.0) continue;
    EXPECT_TRUE(found) << a.benchmark << ": " << a.ours;
    ++matched;
  }
  EXPECT_GE(matched, 7u);
  EXPECT_NE(out.summary.find("MOABB, BNCI2014-001"), std::string::npos);
  EXPECT_NE(out.trials_csv.find("bnci2014_009_p300,xDAWN + LDA,0,auc_pct,1,"), std::string::npos);
}

TEST(RealismBenchmarks, SameSeedSameBytesAndABenchmarkCanBeLeftOut) {
  const auto a = run::execute(registry(), small({"realism.bnci2014_001_mi.enabled=false"}));
  const auto b = run::execute(registry(), small({"realism.bnci2014_001_mi.enabled=false"}));
  EXPECT_EQ(a.metrics.dump(), b.metrics.dump());
  EXPECT_EQ(a.trials_csv, b.trials_csv);
  EXPECT_FALSE(a.metrics["benchmarks"].contains("bnci2014_001_mi"));
}

TEST(RealismBenchmarks, TheSameBytesOnOneAndOnThreeThreads) {
  // Every (benchmark, subject) session is evaluated in its own slot (engine/run/parallel.hpp);
  // merged in order, the figures and their per-subject values do not depend on the thread count.
  const auto sc = small();
  run::set_worker_threads(1);
  const auto one = run::execute(registry(), sc);
  run::set_worker_threads(3);
  const auto three = run::execute(registry(), sc);
  run::set_worker_threads(1);
  EXPECT_EQ(one.metrics.dump(), three.metrics.dump());
  EXPECT_EQ(one.trials_csv, three.trials_csv);
  EXPECT_EQ(one.summary, three.summary);
}

TEST(RealismBenchmarks, WindowsThatDoNotFitTheTrialAndNoBenchmarkAreRefused) {
  try {
    small({"realism.kalunga2016_ssvep.windows=[4.8]"});
    FAIL() << "a 4.8 s window from 0.5 s in a 5 s trial was accepted";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("realism.kalunga2016_ssvep.windows"), std::string::npos) << e.what();
  }
  EXPECT_THROW(small({"realism.kalunga2016_ssvep.enabled=false", "realism.ha2021_ssvep.enabled=false", "realism.bnci2014_001_mi.enabled=false",
                      "realism.bnci2014_009_p300.enabled=false"}),
               scenario::ScenarioError);
}

TEST(RealismBenchmarks, SubjectsFirstPicksThePopulationsSubjects) {
  // subjects.first = 1, count = 1 is subject 1 of the population: its figures are the second
  // per-subject values of a run of subjects 0 and 1 (which differ from the first's), and
  // trials.csv names it 1. On the MI benchmark, whose AUCs differ from subject to subject.
  const std::vector<std::string> mi_only{"realism.kalunga2016_ssvep.enabled=false", "realism.ha2021_ssvep.enabled=false",
                                         "realism.bnci2014_009_p300.enabled=false"};
  const auto both = run::execute(registry(), small(mi_only));
  std::vector<std::string> second = mi_only;
  second.insert(second.end(), {"subjects.first=1", "subjects.count=1"});
  const auto one = run::execute(registry(), small(second));
  // figures: method -> window -> metric -> {mean, ..., per_subject}.
  const auto& all = both.metrics["benchmarks"]["bnci2014_001_mi"]["figures"];
  const auto& alone = one.metrics["benchmarks"]["bnci2014_001_mi"]["figures"];
  int compared = 0, differ = 0;
  for (const auto& [method, windows] : all.items())
    for (const auto& [window, metrics] : windows.items())
      for (const auto& [metric, figure] : metrics.items()) {
        const auto& mine = alone.at(method).at(window).at(metric)["per_subject"];
        ASSERT_EQ(mine.size(), 1u) << method << " " << window << " " << metric;
        EXPECT_EQ(mine[0], figure["per_subject"][1]) << method << " " << window << " " << metric;
        differ += figure["per_subject"][0] != figure["per_subject"][1];
        ++compared;
      }
  EXPECT_GE(compared, 6);  // CSP + LDA, MDM, TS + LR: AUC and accuracy
  EXPECT_GT(differ, 0);    // so that subject 0's figures could not pass for subject 1's
  // trials.csv: benchmark,method,condition_s,metric,subject,value; every row of subject 1.
  std::istringstream rows(one.trials_csv);
  std::string line;
  std::getline(rows, line);
  int n = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 6u) << line;
    EXPECT_EQ(cells[4], "1") << line;
    ++n;
  }
  EXPECT_EQ(n, compared);
}
