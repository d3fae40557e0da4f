// `bcisim sweep` end to end, through the real executable: one row per grid point with its
// values, byte-identical summaries whatever -j, resumption of a killed sweep (only the points
// without a complete directory run again), and bad grids refused (exit 2) before anything is
// written. The scenario is the fast plant_step one; the swept keys are its analysis gain and lambda.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/sweep.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;

namespace {

using Result = bcisim::cli_test::CliResult;
using bcisim::cli_test::slurp;

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "sweep";

Result run_cli(const std::string& args) { return bcisim::cli_test::run_bcisim(args, kScratchRoot); }

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// sweep.csv -> rows of cells (the test's values hold no quotes; a quoted cell is unquoted).
std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) cells.emplace_back();
      else cells.back().push_back(c);
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? header.size() : static_cast<std::size_t>(it - header.begin());
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const std::string kPlant = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_plant.yaml";
// 3 x 2 points; the plant experiment has no "control" metrics, so name its own.
const std::string kGrid = " --grid analysis.lambda=0.25,0.5,1 --grid analysis.gain=1,2";
const std::string kMetrics = " --metrics analysis.linear_step --metrics analysis.stability_margin_gain";
const std::vector<std::string> kLambdas{"0.25", "0.5", "1"};
const std::vector<std::string> kGains{"1", "2"};

Result sweep(const fs::path& out, const std::string& extra = "") {
  return run_cli("sweep " + kPlant + kGrid + kMetrics + extra + " --out " + out.string());
}

std::vector<fs::path> point_dirs(const fs::path& out) {
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(out / "points")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace

TEST(Sweep, OneRowPerPointWithItsGridValuesAndMetrics) {
  const fs::path out = scratch("rows") / "s";
  const Result r = sweep(out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  const auto rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 1u + kLambdas.size() * kGains.size());
  const auto& header = rows[0];
  EXPECT_EQ(header[0], "analysis.lambda");
  EXPECT_EQ(header[1], "analysis.gain");
  EXPECT_EQ(header.back(), "status");
  EXPECT_TRUE(std::is_sorted(header.begin() + 2, header.end() - 1)) << "metric columns are sorted";
  const std::size_t gain_col = column(header, "analysis.linear_step.gain");
  const std::size_t margin_col = column(header, "analysis.stability_margin_gain");
  ASSERT_LT(gain_col, header.size());
  ASSERT_LT(margin_col, header.size());
  ASSERT_LT(column(header, "analysis.linear_step.peak_overshoot_pct"), header.size());
  EXPECT_EQ(column(header, "motor.peak_current_a"), header.size()) << "only the selected prefixes";

  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size());
    // Product order, the first --grid slowest.
    EXPECT_EQ(row[0], kLambdas[i / kGains.size()]) << "row " << i;
    EXPECT_EQ(row[1], kGains[i % kGains.size()]) << "row " << i;
    EXPECT_EQ(row.back(), "ok");
    // The point's run used its grid values: metrics.json reports the gain it was given.
    EXPECT_DOUBLE_EQ(std::stod(row[gain_col]), std::stod(row[1]));
    // The margin depends on lambda only (eq. 19): same within a lambda, different across.
    if (i % kGains.size() == 1) {
      EXPECT_EQ(row[margin_col], rows[i][margin_col]);
    }
    if (i >= kGains.size()) {
      EXPECT_NE(row[margin_col], rows[i + 1 - kGains.size()][margin_col]);
    }
  }
  // lambda = 0.5 is the shipped scenario's value: margin 4.11 (Section IV).
  EXPECT_NEAR(std::stod(rows[3][margin_col]), 4.11, 0.01);

  // Each point is its own complete run directory, equal to an ordinary `bcisim run`.
  const auto dirs = point_dirs(out);
  ASSERT_EQ(dirs.size(), 6u);
  EXPECT_EQ(dirs[0].filename(), "000_analysis.lambda=0.25_analysis.gain=1");
  EXPECT_EQ(dirs[5].filename(), "005_analysis.lambda=1_analysis.gain=2");
  for (const auto& d : dirs) {
    EXPECT_TRUE(fs::is_regular_file(d / "metrics.json")) << d;
    EXPECT_TRUE(fs::is_regular_file(d / "scenario.resolved.yaml")) << d;
  }
  const fs::path single = out.parent_path() / "single";
  ASSERT_EQ(run_cli("run " + kPlant + " --set analysis.lambda=1 --set analysis.gain=2 --out " + single.string()).exit_code, 0);
  EXPECT_EQ(slurp(single / "metrics.json"), slurp(dirs[5] / "metrics.json"));

  // sweep.json: the grid and every point's values, directory and status.
  const auto j = nlohmann::json::parse(slurp(out / "sweep.json"));
  EXPECT_EQ(j["grid"][0]["key"], "analysis.lambda");
  EXPECT_EQ(j["grid"][1]["values"], nlohmann::json({"1", "2"}));
  ASSERT_EQ(j["points"].size(), 6u);
  EXPECT_EQ(j["points"][3]["values"]["analysis.lambda"], "0.5");
  EXPECT_EQ(j["points"][3]["values"]["analysis.gain"], "2");
  EXPECT_EQ(j["points"][3]["status"], "ok");
  EXPECT_TRUE(fs::is_directory(out / j["points"][3]["dir"].get<std::string>()));
  EXPECT_EQ(j["summary"]["failed"], 0);

  // The table on stdout; nothing half-written left behind; no progress off a terminal.
  EXPECT_NE(r.out.find("6 points, 6 ok, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("analysis.lambda"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }
}

TEST(Sweep, SameSweepTwiceGivesIdenticalBytes) {
  const fs::path dir = scratch("determinism");
  const Result a = sweep(dir / "a");
  const Result b = sweep(dir / "b");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(slurp(dir / "a" / "sweep.csv"), slurp(dir / "b" / "sweep.csv"));
  EXPECT_EQ(slurp(dir / "a" / "sweep.json"), slurp(dir / "b" / "sweep.json"));
}

TEST(Sweep, ParallelJobsGiveTheSameBytesAsOne) {
  const fs::path dir = scratch("jobs");
  const Result one = sweep(dir / "j1", " -j 1");
  const Result three = sweep(dir / "j3", " -j 3");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_NE(three.err.find("3 at a time"), std::string::npos) << three.err;
  const std::string csv = slurp(dir / "j1" / "sweep.csv");
  EXPECT_FALSE(csv.empty());
  EXPECT_EQ(csv, slurp(dir / "j3" / "sweep.csv"));
  EXPECT_EQ(slurp(dir / "j1" / "sweep.json"), slurp(dir / "j3" / "sweep.json"));
  for (const auto& d : point_dirs(dir / "j1")) {
    for (const char* f : {"metrics.json", "events.jsonl", "trials.csv", "scenario.resolved.yaml"}) {
      EXPECT_EQ(slurp(d / f), slurp(dir / "j3" / "points" / d.filename() / f)) << d.filename() << "/" << f;
    }
  }
}

TEST(Sweep, ResumeRunsOnlyThePointsWithoutACompleteDirectory) {
  const fs::path out = scratch("resume") / "s";
  ASSERT_EQ(sweep(out).exit_code, 0);
  const std::string csv = slurp(out / "sweep.csv");
  const std::string json = slurp(out / "sweep.json");
  const auto dirs = point_dirs(out);
  ASSERT_EQ(dirs.size(), 6u);
  // A marker in every complete point: a point that runs again replaces its directory.
  for (const auto& d : dirs) std::ofstream(d / "marker") << "untouched";

  // What a sweep killed mid-way leaves: no summary, a point never committed (only its staging
  // directory, half written), the others complete.
  fs::remove(out / "sweep.csv");
  fs::remove(out / "sweep.json");
  fs::remove_all(dirs[3]);
  fs::create_directories(dirs[3].string() + ".partial");
  std::ofstream(dirs[3].string() + ".partial/trials.csv") << "half";

  const Result r = sweep(out, " -j 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("5 of 6 points already complete"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("running 1 of 6 points"), std::string::npos) << r.err;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    EXPECT_EQ(fs::exists(dirs[i] / "marker"), i != 3) << dirs[i] << (i == 3 ? " was not recomputed" : " was recomputed");
  }
  EXPECT_TRUE(fs::is_regular_file(dirs[3] / "metrics.json"));
  EXPECT_FALSE(fs::exists(dirs[3].string() + ".partial"));
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
  EXPECT_EQ(slurp(out / "sweep.json"), json);

  // Everything complete: nothing runs, the summary is written again, the same.
  const Result again = sweep(out);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("6 of 6 points already complete"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("running"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);

  // --force recomputes every point.
  const Result forced = sweep(out, " --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("running 6 of 6 points"), std::string::npos) << forced.err;
  for (const auto& d : dirs) EXPECT_FALSE(fs::exists(d / "marker")) << d;
  EXPECT_EQ(slurp(out / "sweep.csv"), csv);
}

TEST(Sweep, PointsOfAnotherScenarioAreRecomputedNotReused) {
  const fs::path dir = scratch("stale");
  ASSERT_EQ(sweep(dir / "s").exit_code, 0);
  const std::string before = slurp(dir / "s" / "sweep.csv");
  // Same grid, another motor: every point's directory holds a run of another scenario.
  const std::string heavier = " --set plant.motor.rotor_inertia=1.2e-3";
  const Result r = sweep(dir / "s", heavier);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_of(r.err, "holds a run of another scenario"), 6) << r.err;
  EXPECT_NE(r.err.find("running 6 of 6 points"), std::string::npos) << r.err;
  ASSERT_EQ(sweep(dir / "fresh", heavier).exit_code, 0);
  EXPECT_EQ(slurp(dir / "s" / "sweep.csv"), slurp(dir / "fresh" / "sweep.csv"));
  EXPECT_NE(slurp(dir / "s" / "sweep.csv"), before);
}

TEST(Sweep, DefaultMetricsAreTheExperimentsOwnFigures) {
  // No --metrics and no sweep.metrics in the file: a plant_step sweep shows its analysis.
  const fs::path out = scratch("default_metrics") / "s";
  const Result r = run_cli("sweep " + kPlant + " --grid analysis.gain=1,2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp(out / "sweep.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')).find("analysis.gain,analysis.crossing_frequency_rad_s,"), 0u) << csv;
  EXPECT_NE(csv.find("analysis.stability_margin_gain"), std::string::npos) << csv;
  // A leaf prefix selects one column.
  const Result leaf = run_cli("sweep " + kPlant + " --grid analysis.gain=1,2 --metrics analysis.linear_step.gain --out " + out.string());
  ASSERT_EQ(leaf.exit_code, 0) << leaf.err;
  EXPECT_EQ(slurp(out / "sweep.csv"), "analysis.gain,analysis.linear_step.gain,status\n1,1.0,ok\n2,2.0,ok\n");
}

TEST(Sweep, AMisspelledMetricsPrefixIsBadInputBeforeAnythingRuns) {
  const fs::path out = scratch("bad_metrics") / "s";
  const Result r = run_cli("sweep " + kPlant + " --grid analysis.gain=1,2 --metrics analysis.linear_stp --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--metrics[1]:1:10: analysis.linear_stp: no metric 'linear_stp' under 'analysis' (did you mean 'linear_step'?)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The closed loop's figures are not the plant's.
  const Result control = run_cli("sweep " + kPlant + " --grid analysis.gain=1 --metrics control --out " + out.string());
  EXPECT_EQ(control.exit_code, 2);
  EXPECT_NE(control.err.find("no metric 'control'; there: bcisim, scenario, experiment"), std::string::npos) << control.err;
}

TEST(Sweep, AFailedRunIsARowWithItsReasonAndEmptyValues) {
  // The decoders experiment refuses more instances than repetitions when it runs (exit 1).
  const fs::path out = scratch("failed") / "s";
  const std::string decoders = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_decoders.yaml";
  const Result r = run_cli("sweep " + decoders + " --set calibration.repetitions=2 --grid evaluation.instances=3,4 --metrics p300 -j 2 --out " +
                           out.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_of(r.err, "failed: evaluation.instances exceeds calibration.repetitions"), 2) << r.err;
  EXPECT_EQ(slurp(out / "sweep.csv"),
            "evaluation.instances,status\n"
            "3,failed: evaluation.instances exceeds calibration.repetitions\n"
            "4,failed: evaluation.instances exceeds calibration.repetitions\n");
  const auto j = nlohmann::json::parse(slurp(out / "sweep.json"));
  EXPECT_EQ(j["summary"]["failed"], 2);
  EXPECT_FALSE(fs::exists(out / "points" / "000_evaluation.instances=3"));
  EXPECT_TRUE(fs::is_regular_file(out / "logs" / "000_evaluation.instances=3.log"));
}

// Bad input: exit 2, one message in the --set style (file:line:col: key: ...), nothing written.
struct BadSweep {
  const char* name;
  const char* args;      // after FILE
  const char* location;  // regex the message must contain
};

// Test names show the case, not the struct's bytes.
void PrintTo(const BadSweep& c, std::ostream* os) { *os << c.name; }

class SweepBadInput : public ::testing::TestWithParam<BadSweep> {};

TEST_P(SweepBadInput, ExitsTwoWithLocationAndWritesNothing) {
  const BadSweep& c = GetParam();
  const fs::path out = scratch(std::string("bad_") + c.name) / "s";
  const Result r = run_cli("sweep " + kPlant + " " + c.args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(c.location))) << "message: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, SweepBadInput,
    ::testing::Values(
        BadSweep{"unknown_key", "--grid analysis.lamda=1,2", "^--grid\\[1\\]:1:10: analysis.lamda: unknown key 'lamda' .*did you mean 'lambda'"},
        BadSweep{"unknown_section", "--grid analysis.gain=1 --grid plant.motr.x=1", "^--grid\\[2\\]:1:7: plant.motr: unknown key 'motr'"},
        BadSweep{"wrong_type", "--grid analysis.gain=1 --grid analysis.lambda=0.5,abc", "^--grid\\[2\\]:1:21: analysis.lambda: expected"},
        BadSweep{"out_of_range", "--grid analysis.lambda=0.5,-1", "^--grid\\[1\\]:1:21: analysis.lambda: expected"},
        BadSweep{"cross_field", "--grid step_response.start_time=0.1,5", "^--grid\\[1\\]:1:30: step_response.start_time: expected a time before"},
        BadSweep{"no_equals", "--grid analysis.lambda", "^--grid\\[1\\]:1:1: expected key.path=v1,v2"},
        BadSweep{"no_values", "--grid analysis.lambda=", "^--grid\\[1\\]:1:17: analysis.lambda: expected at least one value"},
        BadSweep{"empty_value", "--grid analysis.lambda=0.5,,1", "^--grid\\[1\\]:1:21: analysis.lambda: expected a value between commas"},
        BadSweep{"empty_segment", "--grid analysis..lambda=1", "^--grid\\[1\\]:1:10: analysis..lambda: expected a key name between dots"},
        BadSweep{"repeated_value", "--grid analysis.lambda=0.5,1,0.5", "^--grid\\[1\\]:1:23: analysis.lambda: value '0.5' appears twice"},
        BadSweep{"repeated_key", "--grid analysis.lambda=1 --grid analysis.lambda=2", "^--grid\\[2\\]:1:1: analysis.lambda: already swept by --grid\\[1\\]"},
        BadSweep{"bad_set", "--set analysis.lamda=1 --grid analysis.gain=1,2", "^--set\\[1\\]:1:10: analysis.lamda: unknown key"},
        BadSweep{"bad_metrics", "--grid analysis.gain=1 --metrics analysis..x", "^--metrics\\[1\\]:1:10: analysis..x: expected"},
        BadSweep{"no_grid", "", "--grid"},
        BadSweep{"bad_jobs", "--grid analysis.gain=1 -j 0", "-j"}),
    [](const auto& info) { return std::string(info.param.name); });

// Two independent errors, one in a --set and one in a --grid key, are both reported by
// plan_sweep, each at its own option: the grid key's error must not keep the "--set[2]" of the
// override the sweep made from it (found by tests/fuzz/fuzz_overrides; the CLI checks the user's
// --set alone first, so through bcisim only the first shows).
TEST(Sweep, ABadSetAndABadGridKeyAreEachLocatedAtTheirOwnOption) {
  try {
    (void)bcisim::run::plan_sweep(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed_oracle.yaml", {"rdsubjects.count=2"},
                                  {"controller.lamsbda=0.25,0.5"});
    ADD_FAILURE() << "plan_sweep accepted two bad keys";
  } catch (const bcisim::scenario::ScenarioError& e) {
    const std::string text = e.what();
    EXPECT_EQ(e.count(), 2u) << text;
    EXPECT_TRUE(std::regex_search(text, std::regex("(^|\n)--set\\[1\\]:1:1: rdsubjects: unknown key"))) << text;
    EXPECT_TRUE(std::regex_search(text, std::regex("(^|\n)--grid\\[1\\]:1:12: controller.lamsbda: unknown key"))) << text;
    EXPECT_EQ(text.find("--set[2]"), std::string::npos) << text;
  }
}

// A sweep shipped as a scenario (sweep.grid): Table X's lambda sweep, on a small configuration
// with perfect oracle decoders and the motors alone, gives one row per lambda with the control
// aggregates of the closed loop.
TEST(Sweep, TheShippedLambdaSweepUsesTheScenariosGrid) {
  const std::string file = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_lambda_sweep.yaml";
  const fs::path out = scratch("lambda_sweep") / "s";
  const std::string sets =
      " --set subjects.count=1 --set task.trials=1 --set arm.kind=none --set online.source=oracle"
      " --set online.p300_oracle.false_positive_rate=0 --set online.mi_oracle.false_positive_rate=0"
      " --set online.ssvep_oracle.false_positive_rate=0";
  const Result r = run_cli("sweep " + file + sets + " -j 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(out / "sweep.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("controller.lambda,", 0), 0u) << header;
  EXPECT_NE(header.find("control.ess_pct.mean"), std::string::npos) << header;
  EXPECT_NE(header.find("control.success_pct"), std::string::npos) << header;
  std::vector<std::string> lambdas;
  while (std::getline(csv, line)) lambdas.push_back(line.substr(0, line.find(',')));
  EXPECT_EQ(lambdas, (std::vector<std::string>{"0.1", "0.5", "1"}));
  // Neither --grid nor sweep.grid: bad input.
  const Result none = run_cli("sweep " + kPlant + " --out " + (out.string() + "_none"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("sweep.grid"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(out.string() + "_none"));
}

// A decoders sweep shipped as a scenario: its sweep.metrics (ssvep) choose the sweep.csv columns
// when no --metrics is given, on a small configuration (two subjects, seven repetitions).
TEST(Sweep, TheShippedSsvepStrengthSweepUsesTheScenariosMetrics) {
  const std::string file = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_ssvep_strength_sweep.yaml";
  const fs::path out = scratch("ssvep_strength") / "s";
  const Result r = run_cli("sweep " + file + " --set subjects.count=2 --set calibration.repetitions=7 --set evaluation.compare_reference=false" +
                           " --grid subjects.population_scale.ssvep_amplitude_uv=1,4 -j 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(out / "sweep.csv"));
  std::string header, weak, strong;
  std::getline(csv, header);
  std::getline(csv, weak);
  std::getline(csv, strong);
  EXPECT_EQ(header.rfind("subjects.population_scale.ssvep_amplitude_uv,ssvep.ca,", 0), 0u) << header;
  EXPECT_EQ(header.find("control."), std::string::npos) << header;
  // Column 2 is ssvep.ca: four times the SSVEP amplitude is decoded better (on these two subjects
  // 7 repetitions are enough to see it; the full figures are in issue 4's note).
  auto ca = [](const std::string& row) {
    const auto a = row.find(',') + 1;
    return std::stod(row.substr(a, row.find(',', a) - a));
  };
  EXPECT_GT(ca(strong), ca(weak) + 10.0) << weak << "\n" << strong;
}

TEST(Sweep, TheTableLeadsWithTableIXsFiguresAndSaysWhenMovementsFailed) {
  // Link 3 starts 1.8 deg below its upper limit: a move up fails at the limit (the run is ok).
  const fs::path out = scratch("headline") / "s";
  const Result r = run_cli("sweep " + std::string(BCISIM_SOURCE_DIR) +
                           "/scenarios/rakshit2020_proposed_oracle.yaml --grid task.trials=4,5 --set subjects.count=1 "
                           "--set 'arm.home=[0, -20, 150, 0, 0, 0]' --set 'task.links=[\"3\"]' --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string header = r.out.substr(r.out.find('\n') + 1, r.out.find('\n', r.out.find('\n') + 1) - r.out.find('\n') - 1);
  // (t_s has no column here: no movement settled in either point, so metrics.json has null.)
  const std::vector<std::string> lead = {"task.trials", "control.ess_pct.mean", "control.overshoot_pct.mean", "control.success_pct",
                                         "control.failed"};
  std::size_t at = 0;
  for (const std::string& column : lead) {
    const std::size_t p = header.find(column, at);
    ASSERT_NE(p, std::string::npos) << column << " not in order in: " << header;
    at = p + column.size();
  }
  EXPECT_NE(r.out.find(" movements failed)"), std::string::npos) << r.out;
}
