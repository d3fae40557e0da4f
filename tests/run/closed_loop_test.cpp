// The closed_loop experiment (issue 5) on small configurations: the loop runs end to end, its
// outputs are complete and reproducible, the perfect-decoder loop does what the paper's scheme
// promises, and calibrated decoders read back from the cache decide exactly as trained.
// The Table IX / X figures are measured by the shipped scenarios, not asserted here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/rakshit2020/closed_loop_experiment.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/metrics_checks.hpp"

using namespace bcisim;

namespace {

using run_test::non_finite_numbers;

std::string scenario_file(const std::string& name) { return std::string(BCISIM_SOURCE_DIR) + "/scenarios/" + name; }

scenario::Scenario load(const std::string& name, std::vector<std::string> sets) {
  return scenario::load_scenario(scenario_file(name), sets);
}

// Perfect oracle twins with fixed latencies: the controller and the person alone.
std::vector<std::string> perfect(std::vector<std::string> extra = {}) {
  std::vector<std::string> s{"online.source=oracle",
                             "online.ssvep_oracle.accuracy=1", "online.ssvep_oracle.false_positive_rate=0",
                             "online.mi_oracle.accuracy=1", "online.mi_oracle.false_positive_rate=0",
                             "online.p300_oracle.accuracy=1", "online.p300_oracle.false_positive_rate=0",
                             "online.errp_oracle.accuracy=1", "online.errp_oracle.false_positive_rate=0",
                             "subjects.count=2", "task.trials=2"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

std::string events_text(const run::ExperimentOutput& out) {
  std::ostringstream s;
  out.events.write_jsonl(s);
  return s.str();
}

double control_mean(const run::ExperimentOutput& out, const char* key) {
  return out.metrics["control"][key]["mean"].get<double>();
}

}  // namespace

TEST(ClosedLoop, ShippedScenariosLoad) {
  for (const char* f : {"rakshit2020_proposed.yaml", "rakshit2020_proposed_oracle.yaml", "rakshit2020_mi_only.yaml",
                        "rakshit2020_mi_only_oracle.yaml", "rakshit2020_mi_errp.yaml", "rakshit2020_mi_errp_oracle.yaml"}) {
    const scenario::Scenario sc = scenario::load_scenario(scenario_file(f), {});
    EXPECT_EQ(sc.experiment, scenario::Experiment::kClosedLoop) << f;
    EXPECT_EQ(sc.subjects.count, 10) << f;
  }
}

TEST(ClosedLoop, PerfectDecodersMoveEveryLinkAndReportEveryMetric) {
  const auto out = run::execute(run::rakshit2020_experiments(), load("rakshit2020_proposed.yaml", perfect({"arm.kind=none"})));
  const auto& c = out.metrics["control"];
  for (const char* key : {"ess_pct", "overshoot_pct", "settling_s"}) {
    ASSERT_TRUE(c[key].is_object()) << key;
    for (const char* s : {"mean", "sd", "ci95", "n"}) EXPECT_TRUE(c[key].contains(s)) << key << "." << s;
  }
  EXPECT_EQ(c["movements"].get<int>(), 2 * 2 * 3);  // subjects x trials x links
  EXPECT_EQ(c["failed"].get<int>(), 0);
  // Every crossing the person saw elicited a P300 that the perfect decoder detected, unless the
  // subject's miss probability swallowed it; a perfect decoder never detects a P300 that is not there.
  EXPECT_EQ(c["detections_false"].get<int>(), 0);
  EXPECT_GT(c["detections_true"].get<int>(), 0);
  // The exponential decay stops every link; with perfect detection most links end near their
  // target (a P300 the subject's brain misses, p300_miss_probability, leaves a link far off).
  std::vector<double> ess;
  for (const auto& s : out.metrics["per_subject"]) EXPECT_TRUE(s["control"]["ess_pct"].is_object());
  std::istringstream rows(out.trials_csv);
  std::string line;
  std::getline(rows, line);  // header; ess_pct is the 16th column
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; i < 16; ++i) std::getline(cells, cell, ',');
    ess.push_back(std::stod(cell));
  }
  ASSERT_EQ(ess.size(), 12u);
  std::sort(ess.begin(), ess.end());
  EXPECT_LT(ess[ess.size() / 2], 5.0);  // median
  EXPECT_EQ(std::count(out.trials_csv.begin(), out.trials_csv.end(), '\n'), 1 + 12);
  EXPECT_NE(out.summary.find("Table IX"), std::string::npos);
}

// Issue 16's cheaper physics does not change the movements beyond their stated bounds: the ODE
// arm with held and braked joints welded and a locked arm not stepped (arm.step_only_what_moves)
// against the full arm stepped at every 1 ms; eq. (11) handed to the motors as its function of
// time (controller.voltage_output: continuous) against the 10 ms staircase, which commands up to
// v0 lambda 10 ms / 2 = 0.5 % more volt-seconds per movement.
TEST(ClosedLoop, WeldingLockedJointsAndTheContinuousVoltageKeepTheMovements) {
  const auto final_and_start_deg = [](const run::ExperimentOutput& out) {
    std::vector<std::pair<double, double>> rows;
    std::istringstream lines(out.trials_csv);
    std::string line;
    std::getline(lines, line);  // header: start_deg and final_deg are the 12th and 14th columns
    while (std::getline(lines, line)) {
      std::istringstream cells(line);
      std::vector<std::string> c;
      for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
      rows.emplace_back(std::stod(c.at(13)), std::stod(c.at(11)));
    }
    return rows;
  };
  const std::vector<std::string> base = perfect({"subjects.count=1", "task.trials=1"});
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> sets = base;
    sets.insert(sets.end(), extra.begin(), extra.end());
    return final_and_start_deg(run::execute(run::rakshit2020_experiments(), load("rakshit2020_proposed.yaml", sets)));
  };
  const auto lean = with({});
  const auto full = with({"arm.step_only_what_moves=false"});
  const auto sampled = with({"controller.voltage_output=sampled"});
  ASSERT_EQ(lean.size(), 3u);
  ASSERT_EQ(full.size(), lean.size());
  ASSERT_EQ(sampled.size(), lean.size());
  for (std::size_t m = 0; m < lean.size(); ++m) {
    const double move = std::abs(lean[m].first - lean[m].second);
    ASSERT_GT(move, 1.0) << m;
    std::printf("movement %zu: %.4f deg moved; welded - full %.3g deg, continuous - sampled %.3g deg\n", m, move,
                lean[m].first - full[m].first, lean[m].first - sampled[m].first);
    EXPECT_LT(std::abs(lean[m].first - full[m].first), 1e-4 * move) << m;      // the arm test's bound
    EXPECT_LT(std::abs(lean[m].first - sampled[m].first), 0.01 * move) << m;   // twice the staircase's surplus
  }
}

TEST(ClosedLoop, SameScenarioAndSeedGiveIdenticalBytes) {
  const auto sc = load("rakshit2020_proposed.yaml", perfect({"arm.kind=none", "subjects.count=1", "trace.enabled=true"}));
  const auto a = run::execute(run::rakshit2020_experiments(), sc);
  const auto b = run::execute(run::rakshit2020_experiments(), sc);
  EXPECT_EQ(a.metrics.dump(), b.metrics.dump());
  EXPECT_EQ(a.trials_csv, b.trials_csv);
  EXPECT_EQ(events_text(a), events_text(b));
  ASSERT_TRUE(a.trace_csv.has_value());
  EXPECT_EQ(*a.trace_csv, *b.trace_csv);
  // Another seed is another experiment.
  auto other = sc;
  other.seed += 1;
  EXPECT_NE(run::execute(run::rakshit2020_experiments(), other).trials_csv, a.trials_csv);
}

TEST(ClosedLoop, ThePaperOrderingOfSteadyStateErrorWithPerfectDecoders) {
  // Structural property of the three schemes, not a tuned figure: with perfect decoders the
  // P300-reversal loop ends closer to the target than open-loop MI, whose stop comes only after
  // the MI decoder has seen the person rest.
  const auto proposed = run::execute(run::rakshit2020_experiments(), load("rakshit2020_proposed.yaml", perfect({"arm.kind=none"})));
  const auto mi_only = run::execute(run::rakshit2020_experiments(), load("rakshit2020_mi_only.yaml", perfect({"arm.kind=none"})));
  EXPECT_LT(control_mean(proposed, "ess_pct"), control_mean(mi_only, "ess_pct"));
}

TEST(ClosedLoop, CalibratedDecodersReadBackFromTheCacheDecideIdentically) {
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache";
  std::filesystem::remove_all(cache);
  const auto sc = load("rakshit2020_proposed.yaml", {"calibration.repetitions=7", "decoders.pso.iterations=5",
                                                     "decoders.pso.particles=6"});
  const std::vector<scenario::rakshit2020::DecoderFamily> families{scenario::rakshit2020::DecoderFamily::kSsvep, scenario::rakshit2020::DecoderFamily::kMi,
                                                      scenario::rakshit2020::DecoderFamily::kP300};
  const auto trained = run::calibrate_online_decoders(sc, 0, families, cache);
  const auto cached = run::calibrate_online_decoders(sc, 0, families, cache);
  kernel::RandomStream rng(kernel::StreamKey{.seed = 5, .path = "test/windows"});
  for (const auto& f : families) {
    EXPECT_FALSE(trained.from_cache.at(f));
    EXPECT_TRUE(cached.from_cache.at(f));
    const auto& a = *trained.by_family.at(f);
    const auto& b = *cached.by_family.at(f);
    const auto rows = static_cast<Eigen::Index>(a.preprocess().channels.size());
    for (int k = 0; k < 20; ++k) {
      Eigen::MatrixXd w(rows, 200);
      for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = rng.normal(0.0, 10.0);
      const auto da = a.decode(w);
      const auto db = b.decode(w);
      EXPECT_EQ(da.label, db.label) << scenario::rakshit2020::to_string(f);
      EXPECT_EQ(da.score, db.score) << scenario::rakshit2020::to_string(f);  // bit for bit
    }
  }
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, RealDecodersRunTheLoop) {
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_real";
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_proposed.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=14",
                                                     "decoders.pso.iterations=10"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_GE(out.metrics["control"]["movements"].get<int>(), 1);
  EXPECT_EQ(out.metrics["decoders"], "real");
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, AJointLimitIsAFailedMovementWithItsReasonAndTheRunGoesOn) {
  // Link 3 starts 1.8 deg below its upper limit (2.65 rad = 151.8 deg): a move up hits it.
  const auto out = run::execute(run::rakshit2020_experiments(), load("rakshit2020_proposed.yaml", perfect({"arm.home=[0, -20, 150, 0, 0, 0]", "task.links=[\"3\"]",
                                                                         "subjects.count=1", "task.trials=6"})));
  EXPECT_GE(out.metrics["control"]["failed"].get<int>(), 1);
  EXPECT_NE(out.trials_csv.find("failed: joint j2n6s300_joint_3 reached its upper limit"), std::string::npos);
  EXPECT_EQ(out.trials_csv.find("nan"), std::string::npos);
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
  // Every trial ran: the trial after a failure starts with a fresh arm.
  std::set<std::string> trials;
  std::istringstream rows(out.trials_csv);
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; i < 3; ++i) std::getline(cells, cell, ',');
    trials.insert(cell);
  }
  EXPECT_EQ(trials.size(), 6u);
}

TEST(ClosedLoop, DecoderSourcesAreSelectablePerDecoder) {
  // Real SSVEP and MI decoders with an oracle P300 twin: only the real ones are calibrated.
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_mixed";
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_proposed.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=7",
                                                     "decoders.pso.iterations=5", "online.p300_source=oracle"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(out.metrics["decoder_sources"]["p300"], "oracle");
  std::size_t cached = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache)) {
    EXPECT_EQ(e.path().filename().string().rfind("p300", 0), std::string::npos) << e.path();
    ++cached;
  }
  EXPECT_EQ(cached, 2u);  // ssvep and mi
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, ReferenceDecodersRunTheLoop) {
  // online.source: reference swaps every paper pipeline for its family's reference method
  // (by default CCA + LDA, CSP + LDA, ERP waveform + shrinkage LDA): calibrated, cached under
  // their own names (with the reference's key), and reported as the source.
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_reference";
  std::filesystem::remove_all(cache);
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_proposed.yaml",
                       {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=7", "online.source=reference"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  for (const char* f : {"ssvep", "mi", "p300"}) EXPECT_EQ(out.metrics["decoder_sources"][f], "reference") << f;
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(cache)) names.insert(e.path().filename().string().substr(0, e.path().filename().string().find("_s0")));
  EXPECT_EQ(names, (std::set<std::string>{"ssvep-reference-cca", "mi-reference-csp", "p300-reference-waveform"}));
  EXPECT_GE(out.metrics["control"]["movements"].get<int>(), 1);
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
  // The check itself can fail: a NaN or an infinity deep in the tree is found.
  EXPECT_EQ(non_finite_numbers(nlohmann::ordered_json{{"a", {{"b", std::nan("")}}}, {"c", {1.0, HUGE_VAL}}}), 2);
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, TheStrongestMiDecoderRunsTheLoop) {
  // online.mi_source: strongest puts the Riemannian tangent space + LR in the loop for MI, cached
  // under its own name.
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_strongest";
  std::filesystem::remove_all(cache);
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_mi_only.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=7", "online.mi_source=strongest"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(out.metrics["decoder_sources"]["mi"], "strongest");
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(cache)) names.insert(e.path().filename().string().substr(0, e.path().filename().string().find("_s0")));
  EXPECT_TRUE(names.contains("mi-strongest")) << *names.begin();
  EXPECT_GE(out.metrics["control"]["movements"].get<int>(), 1);
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, TheStrongestErrpDecoderRunsTheMiErrpLoop) {
  // online.errp_source: strongest puts xDAWN + shrinkage LDA on the ErrP band (the ten electrodes
  // of rakshit2020_mi_errp.yaml) in the MI+ErrP loop, cached under its own name with its threshold.
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_errp_strongest";
  std::filesystem::remove_all(cache);
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_mi_errp.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=7",
                                                     "online.source=oracle", "online.errp_source=strongest"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(out.metrics["decoder_sources"]["errp"], "strongest");
  EXPECT_EQ(out.metrics["decoder_sources"]["mi"], "oracle");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(cache)) {
    names.push_back(e.path().filename().string().substr(0, e.path().filename().string().find("_s0")));
    std::ifstream in(e.path());
    const auto j = nlohmann::json::parse(in).at("content");  // the entry's content (calibration_cache.hpp)
    EXPECT_EQ(j["model"]["name"].get<std::string>(), "xdawn_erp");
    EXPECT_EQ(j["model"]["options"]["channels"].size(), 10u);
    EXPECT_DOUBLE_EQ(j["model"]["options"]["low_hz"].get<double>(), 1.0);
    EXPECT_TRUE(j.contains("erp_threshold"));
  }
  EXPECT_EQ(names, std::vector<std::string>{"errp-strongest"});
  EXPECT_GE(out.metrics["control"]["movements"].get<int>(), 1);
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, AChosenReferenceAndAccumulatedP300EvidenceRunTheLoop) {
  // online.p300_reference picks the xDAWN covariances for source reference, and
  // online.erp_detection: accumulate detects on the evidence of the overlapping windows; the
  // cache entry says both.
  const auto cache = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / "closed_loop_cache_chosen_reference";
  std::filesystem::remove_all(cache);
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = load("rakshit2020_proposed.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=14",
                                                      "online.source=oracle", "online.p300_source=reference",
                                                      "online.p300_reference=xdawn_covariance", "online.erp_detection=accumulate"});
  const auto out = run::execute(run::rakshit2020_experiments(), sc);
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(out.metrics["decoder_sources"]["p300"], "reference");
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(cache)) names.insert(e.path().filename().string().substr(0, e.path().filename().string().find("_s0")));
  EXPECT_TRUE(names.contains("p300-reference-xdawn_covariance-accumulated")) << *names.begin();
  // The cached entry holds the evidence model, its threshold positive.
  for (const auto& e : std::filesystem::directory_iterator(cache)) {
    std::ifstream in(e.path());
    const auto j = nlohmann::json::parse(in).at("content");  // the entry's content (calibration_cache.hpp)
    ASSERT_TRUE(j.contains("erp_evidence"));
    EXPECT_GT(j["erp_evidence"]["threshold"].get<double>(), 0.0);
  }
  EXPECT_GE(out.metrics["control"]["movements"].get<int>(), 1);
  EXPECT_EQ(non_finite_numbers(out.metrics), 0);
  std::filesystem::remove_all(cache);
}

TEST(ClosedLoop, TheSummarySaysNaWithItsCountWhenNoMovementSettled) {
  // MI only with its oracle never settles within 2 % (it stops only after the decoder has seen
  // the person rest): t_s is a statistic over no movement and must not print as 0.000.
  const auto out = run::execute(run::rakshit2020_experiments(), load("rakshit2020_mi_only_oracle.yaml", {"subjects.count=1", "task.trials=1", "arm.kind=none"}));
  ASSERT_TRUE(out.metrics["control"]["settling_s"].is_null());
  const std::string& s = out.summary;
  EXPECT_NE(s.find("1 subject x 1 trial, 3 movements"), std::string::npos) << s;
  const std::size_t ts = s.find("t_s (s)");
  ASSERT_NE(ts, std::string::npos) << s;
  const std::string ts_line = s.substr(ts, s.find('\n', ts) - ts);
  EXPECT_NE(ts_line.find("n/a       n/a   0 of 3 settled"), std::string::npos) << ts_line;
  EXPECT_EQ(ts_line.find("0.000"), std::string::npos) << ts_line;
  // The means state their n.
  EXPECT_NE(s.find("3 movements (3 in the means, 0 failed, 0 without motion)"), std::string::npos) << s;
  EXPECT_NE(s.find("e_ss (%) "), std::string::npos) << s;
  EXPECT_NE(s.find("of 3 movements"), std::string::npos) << s;
}
