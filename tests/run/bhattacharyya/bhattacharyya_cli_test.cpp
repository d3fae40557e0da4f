// Paper 3's experiments through the bcisim executable: the training sessions written as EDF+
// with their annotations, the offline evaluation's Table 2 beside the paper's, the same seed
// giving the same bytes, and bad scenarios refused with file:line:col, exit 2, nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;
using namespace bcisim::cli_test;

namespace {

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "bhattacharyya_cli";
const std::string kSource = BCISIM_SOURCE_DIR;
const std::string kSynth = kSource + "/scenarios/bhattacharyya_synth.yaml";
const std::string kOffline = kSource + "/scenarios/bhattacharyya_offline.yaml";
// One subject, one short session: enough for every figure, small enough for a unit test.
const std::string kSmall = " --set subjects.count=1 --set protocol.sessions=1 --set protocol.trials_per_session=24";

CliResult cli(const std::string& args) { return run_bcisim(args, kScratchRoot); }

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string metrics_without_revision(const fs::path& dir) {
  nlohmann::json m = nlohmann::json::parse(read(dir / "metrics.json"));
  m.erase("bcisim");
  return m.dump();
}

TEST(BhattacharyyaSynth, WritesOneEdfPerSessionWithTheCues) {
  const fs::path out = scratch("synth") / "run";
  const CliResult r = cli("synth " + kSynth + " --set subjects.count=1 --set protocol.sessions=2 --set protocol.trials_per_session=6 --out " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* session : {"session-1.edf", "session-2.edf"}) {
    const std::string edf = read(out / "s00" / session);
    ASSERT_GT(edf.size(), 256u) << session;
    EXPECT_EQ(edf.substr(0, 8), "0       ");
    // 19 signals plus the annotation signal.
    EXPECT_EQ(std::stoi(edf.substr(252, 4)), 20) << session;
    EXPECT_NE(edf.find("mi "), std::string::npos) << "no imagery annotation in " << session;
  }
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["sampling_rate_hz"], 250);
  ASSERT_EQ(m["subjects"][0]["sessions"].size(), 2u);
  // 2 s lead-in + 6 trials x 7 s + 1 s tail.
  EXPECT_DOUBLE_EQ(m["subjects"][0]["sessions"][0]["duration_s"].get<double>(), 45.0);
  const std::string events = read(out / "events.jsonl");
  EXPECT_NE(events.find("\"label\":"), std::string::npos);
}

TEST(BhattacharyyaOffline, Table2AndTheFriedmanTestBesideThePapers) {
  const fs::path out = scratch("offline") / "run";
  const CliResult r = cli("evaluate " + kOffline + kSmall + " --set offline.folds=4 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["trials_per_subject"], 24);
  EXPECT_EQ(m["imagery_windows_per_subject"], 24 * 6);  // imagery_span [0.5, 3.5] s in 0.5 s windows
  EXPECT_EQ(m["windows_per_subject"], 24 * 9);          // + rest_span [0.5, 2] s
  ASSERT_EQ(m["classifiers"].size(), 6u);
  double rank_sum = 0.0;
  for (const auto& [name, c] : m["classifiers"].items()) {
    const double a = c["accuracy_pct"].get<double>();
    EXPECT_GE(a, 0.0) << name;
    EXPECT_LE(a, 100.0) << name;
    EXPECT_TRUE(c["paper"].contains("accuracy_pct")) << name;
    rank_sum += c["mean_rank"].get<double>();
  }
  EXPECT_DOUBLE_EQ(rank_sum, 21.0);  // ranks 1..6 of one subject
  EXPECT_EQ(m["classifiers"]["gaussian_nb"]["paper"]["accuracy_pct"].get<double>(), 76.88);
  EXPECT_EQ(m["friedman"]["paper_statistic"].get<double>(), 46.598);
  EXPECT_NEAR(m["friedman"]["critical_value"].get<double>(), 11.07, 0.005);
  const std::string trials = read(out / "trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 6) << trials;
  EXPECT_NE(r.out.find("Friedman (eq. 14)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(paper 46.598)"), std::string::npos) << r.out;
}

TEST(BhattacharyyaOffline, SameSeedSameBytes) {
  const fs::path a = scratch("same_a") / "run";
  const fs::path b = scratch("same_b") / "run";
  const std::string args = kSmall + " --set offline.folds=3 --set offline.classifiers=[gaussian_nb,lda] --out ";
  ASSERT_EQ(cli("evaluate " + kOffline + args + a.string()).exit_code, 0);
  ASSERT_EQ(cli("evaluate " + kOffline + args + b.string()).exit_code, 0);
  EXPECT_EQ(metrics_without_revision(a), metrics_without_revision(b));
  EXPECT_EQ(read(a / "trials.csv"), read(b / "trials.csv"));
}

TEST(BhattacharyyaOffline, BadInputIsRefusedAndNothingIsWritten) {
  const fs::path out = scratch("bad") / "run";
  const CliResult r = cli("evaluate " + kOffline + " --set protocol.trials_per_session=50 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("protocol.trials_per_session: expected a multiple of 6"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

const std::string kPlanner = kSource + "/scenarios/bhattacharyya_planner.yaml";
// Three via-points, two runs: every optimiser and the ODE arm, in a few seconds.
const std::string kShortPath = " --set planner.via_theta=[20,20,30] --set planner.via_phi=[25,35,35] --set planner.runs=2";

TEST(BhattacharyyaPlanner, Table4BesideThePapersAndTheOdeArm) {
  const fs::path out = scratch("planner") / "run";
  const CliResult r = cli("run " + kPlanner + kShortPath + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["segments"], 2);
  for (const char* name : {"de", "de_conventional", "pso", "iwo"}) {
    const auto& o = m["optimizers"][name];
    ASSERT_TRUE(o.is_object()) << name;
    EXPECT_EQ(o["failed_runs"], 0) << name;
    EXPECT_GT(o["energy_j_s"]["mean"].get<double>(), 0.0) << name;
    // DE/PSO with 50 members and the 20-iteration stall rule cost at least 50 + 20 x 50 per segment.
    if (std::string(name) != "iwo") {
      EXPECT_GE(o["evaluations_per_segment"].get<double>(), 1050.0) << name;
    }
    EXPECT_TRUE(o["paper"].contains("energy")) << name;
  }
  EXPECT_EQ(m["optimizers"]["de"]["paper"]["energy"].get<double>(), 1.039e4);
  // The conventional F reaches a minimum at least as low as the printed F = 10 on average.
  EXPECT_LE(m["optimizers"]["de_conventional"]["energy_j_s"]["mean"].get<double>(),
            m["optimizers"]["de"]["energy_j_s"]["mean"].get<double>() + 1e-9);
  ASSERT_EQ(m["ode_arm"]["status"], "ok") << m["ode_arm"].dump();
  // With the joint limits enforced (the default) the ODE arm follows the plan: within 2 deg on
  // both joints (measured: about 0.7 deg along Fig. 5's path), and the ODE bodies' integral of E
  // within 0.1 % of the model's along the same ticks.
  EXPECT_EQ(m["limits_enforced"], true);
  EXPECT_LT(m["ode_arm"]["max_tracking_error_deg"][0].get<double>(), 2.0);
  EXPECT_LT(m["ode_arm"]["max_tracking_error_deg"][1].get<double>(), 2.0);
  EXPECT_NEAR(m["ode_arm"]["ode_integral_j_s"].get<double>(), m["ode_arm"]["model_integral_j_s"].get<double>(),
              1e-3 * m["ode_arm"]["model_integral_j_s"].get<double>());
  // The objective recomputed on the 1 ms ticks agrees with the planner's adaptive Simpson.
  EXPECT_NEAR(m["ode_arm"]["model_integral_j_s"].get<double>(), m["ode_arm"]["planner_objective_j_s"].get<double>(),
              1e-3 * m["ode_arm"]["planner_objective_j_s"].get<double>());
  EXPECT_GT(m["ode_arm"]["electrical_input_j"].get<double>(), 0.0);
  // The rest-to-rest baseline on the same arm, its objective that of the cubics it follows.
  ASSERT_EQ(m["ode_arm_rest_to_rest"]["status"], "ok") << m["ode_arm_rest_to_rest"].dump();
  EXPECT_GT(m["ode_arm_rest_to_rest"]["electrical_input_j"].get<double>(), 0.0);
  EXPECT_LT(m["ode_arm_rest_to_rest"]["max_tracking_error_deg"][0].get<double>(), 2.0);
  EXPECT_NEAR(m["ode_arm_rest_to_rest"]["model_integral_j_s"].get<double>(), m["ode_arm_rest_to_rest"]["planner_objective_j_s"].get<double>(),
              1e-3 * m["ode_arm_rest_to_rest"]["planner_objective_j_s"].get<double>());
  const std::string trials = read(out / "trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 4 * 2) << trials;
  EXPECT_NE(r.out.find("Table 4"), std::string::npos) << r.out;
}

// The paper's criterion as printed (no limits): the free optimum leaves the arm's 45 deg/s.
TEST(BhattacharyyaPlanner, WithoutTheLimitsThePlansLeaveTheArmsSpeedRange) {
  const fs::path out = scratch("planner_free") / "run";
  const CliResult r = cli("run " + kPlanner + kShortPath + " --set planner.limits.enforce=false --set planner.ode_arm=false --set planner.optimizers=[de_conventional] --out " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["limits_enforced"], false);
  EXPECT_GT(m["optimizers"]["de_conventional"]["segments_beyond_limits"].get<int>(), 0);
  EXPECT_GT(m["optimizers"]["de_conventional"]["worst_excess_speed_deg_s"].get<double>(), 45.0);
}

TEST(BhattacharyyaPlanner, SameSeedSameBytes) {
  const fs::path a = scratch("planner_a") / "run";
  const fs::path b = scratch("planner_b") / "run";
  const std::string args = kShortPath + " --set planner.ode_arm=false --out ";
  ASSERT_EQ(cli("run " + kPlanner + args + a.string()).exit_code, 0);
  ASSERT_EQ(cli("run " + kPlanner + args + b.string()).exit_code, 0);
  EXPECT_EQ(metrics_without_revision(a), metrics_without_revision(b));
  EXPECT_EQ(read(a / "trials.csv"), read(b / "trials.csv"));
}

struct BadPlanner {
  const char* set;
  const char* message;
};

TEST(BhattacharyyaPlanner, BadInputIsRefusedAndNothingIsWritten) {
  const BadPlanner cases[] = {
      {"planner.via_theta=[20,130]", "planner.via_theta[1]: expected a number in [0, 120] (deg), got 130"},
      {"planner.via_theta=[20]", "planner.via_theta: expected a list of numbers in [0, 120] (deg) with 2 to 1000 elements, got a list of 1"},
      {"planner.via_phi=[25,35]", "planner.via_phi: expected as many values as planner.via_theta (12)"},
      {"planner.arm.fore_mass=-1", "planner.arm.fore_mass: expected a number in (0, 100] (kg), got -1"},
      {"planner.arm.upper_length=0", "planner.arm.upper_length: expected a number in (0, 5] (m), got 0"},
      {"planner.de.population=3", "planner.de.population: expected an integer in [4, 10000], got 3"},
      {"planner.de.crossover=1.5", "planner.de.crossover: expected a number in [0, 1], got 1.5"},
      {"planner.arm.upper_mass=3", "planner.arm.upper_mass: expected 2 (the ODE arm's"},
      {"planner.limits.upper=-10", "planner.limits.upper: expected above planner.limits.lower (5 deg), got -10"},
      {"planner.limits.upper=80", "planner.via_theta: expected angles inside planner.limits [5, 80] deg, or planner.limits.enforce: false, got 90"},
      {"planner.limits.speed=0", "planner.limits.speed: expected a number in (0, 3600] (deg/s), got 0"},
  };
  for (const BadPlanner& c : cases) {
    const fs::path out = scratch("bad_planner") / "run";
    const CliResult r = cli("run " + kPlanner + " --set " + c.set + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.set;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.set << ": " << r.err;
    // file:line:col of the --set (":1:") or, for a key the --set makes wrong, of that key in the file.
    EXPECT_TRUE(std::regex_search(r.err, std::regex(":[0-9]+:[0-9]+: "))) << c.set << ": no file:line:col in " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.set;
  }
}

}  // namespace

namespace {

const std::string kOnline = kSource + "/scenarios/bhattacharyya_online.yaml";
const std::string kOnlineOracle = kSource + "/scenarios/bhattacharyya_online_oracle.yaml";

TEST(BhattacharyyaOnline, TheOracleTwinGivesTable3BesideThePapers) {
  const fs::path out = scratch("online_oracle") / "run";
  const CliResult r = cli("run " + kOnlineOracle + " --set subjects.count=2 --set online.runs_per_subject=2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["decoder"], "oracle");
  const double hits = m["successful_hits_pct"].get<double>();
  EXPECT_GE(hits, 0.0);
  EXPECT_LE(hits, 100.0);
  EXPECT_EQ(m["paper"]["successful_hits_pct"].get<double>(), 85.0);
  ASSERT_EQ(m["targets"].size(), 5u);
  int runs = 0;
  for (const auto& t : m["targets"]) runs += t["runs"].get<int>();
  EXPECT_EQ(runs, 4);
  EXPECT_EQ(m["targets"][4]["paper_time_s"].get<double>(), 96.0);
  // The twin is right about 77 % of the time: far above the six-class chance.
  EXPECT_GT(m["online_accuracy_pct"].get<double>(), 50.0);
  EXPECT_GT(m["energy_per_run_j_s"].get<double>(), 0.0);
  const std::string trials = read(out / "trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 1 + 4) << trials;
  // Every decision is in the event log with what the person intended and what was decoded.
  const std::string events = read(out / "events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"decision\""), std::string::npos);
  EXPECT_NE(events.find("\"intended\":"), std::string::npos);
  EXPECT_NE(r.out.find("Table 3"), std::string::npos) << r.out;
}

TEST(BhattacharyyaOnline, TheRealDecoderRunsTheLoopThroughTheSimulatedBrain) {
  const fs::path out = scratch("online_real") / "run";
  const CliResult r = cli("run " + kOnline + " --set subjects.count=1 --set protocol.sessions=1 --set protocol.trials_per_session=24" +
                          " --set online.runs_per_subject=1 --set online.max_duration=5 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  EXPECT_EQ(m["decoder"], "tree:gaussian_nb");
  EXPECT_EQ(m["per_subject"][0]["calibration_windows"].get<double>(), 24 * 9);
  const std::string trials = read(out / "trials.csv");
  ASSERT_EQ(std::count(trials.begin(), trials.end(), '\n'), 2) << trials;
  // 5 s of decisions every 0.5 s, unless the target was hit first.
  const std::string events = read(out / "events.jsonl");
  std::size_t n = 0;
  for (std::size_t at = events.find("\"kind\":\"decision\""); at != std::string::npos; at = events.find("\"kind\":\"decision\"", at + 1)) ++n;
  EXPECT_GE(n, 1u);
  EXPECT_LE(n, 10u);
}

// online.ode_arm: the ODE arm with its CVODE motors follows every planned segment (the plans keep
// planner.limits): tracking within 2 deg (measured: about 0.55 deg), the motors' energy per run.
TEST(BhattacharyyaOnline, TheOdeArmFollowsEverySegmentAndItsMotorsEnergyIsBooked) {
  const fs::path out = scratch("online_ode") / "run";
  const CliResult r =
      cli("run " + kOnlineOracle + " --set subjects.count=1 --set online.runs_per_subject=2 --set online.ode_arm=true --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(read(out / "metrics.json"));
  ASSERT_TRUE(m["ode_arm"].is_object()) << m.dump();
  EXPECT_EQ(m["ode_arm"]["failed_runs"], 0);
  EXPECT_GT(m["ode_arm"]["electrical_per_run_j"].get<double>(), 0.0);
  EXPECT_GT(m["ode_arm"]["max_tracking_error_deg"].get<double>(), 0.0);
  EXPECT_LT(m["ode_arm"]["max_tracking_error_deg"].get<double>(), 2.0);
  const std::string trials = read(out / "trials.csv");
  EXPECT_EQ(trials.rfind("subject,run,", 0), 0u);
  EXPECT_NE(trials.find(",arm_electrical_j,arm_max_error_deg,arm_status\n"), std::string::npos) << trials;
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 3) << trials;
  std::size_t ok = 0;
  for (std::size_t at = trials.find(",ok\n"); at != std::string::npos; at = trials.find(",ok\n", at + 1)) ++ok;
  EXPECT_EQ(ok, 2u) << trials;
  // The same figures of the plan as without the arm: the arm only follows.
  const fs::path plain = scratch("online_plain") / "run";
  ASSERT_EQ(cli("run " + kOnlineOracle + " --set subjects.count=1 --set online.runs_per_subject=2 --out " + plain.string()).exit_code, 0);
  const nlohmann::json p = nlohmann::json::parse(read(plain / "metrics.json"));
  EXPECT_EQ(m["successful_hits_pct"], p["successful_hits_pct"]);
  EXPECT_EQ(m["energy_per_run_j_s"], p["energy_per_run_j_s"]);
  EXPECT_FALSE(p.contains("ode_arm"));
  EXPECT_NE(r.out.find("ODE arm: motors drew"), std::string::npos) << r.out;
}

TEST(BhattacharyyaOnline, SameSeedSameBytes) {
  const fs::path a = scratch("online_a") / "run";
  const fs::path b = scratch("online_b") / "run";
  const std::string args = " --set subjects.count=1 --set online.runs_per_subject=1 --out ";
  ASSERT_EQ(cli("run " + kOnlineOracle + args + a.string()).exit_code, 0);
  ASSERT_EQ(cli("run " + kOnlineOracle + args + b.string()).exit_code, 0);
  EXPECT_EQ(metrics_without_revision(a), metrics_without_revision(b));
  EXPECT_EQ(read(a / "trials.csv"), read(b / "trials.csv"));
  EXPECT_EQ(read(a / "events.jsonl"), read(b / "events.jsonl"));
}

TEST(BhattacharyyaOnline, BadInputIsRefusedAndNothingIsWritten) {
  const BadPlanner cases[] = {
      {"online.target_theta=[30,130]", "online.target_theta[1]: expected a number in [0, 120] (deg), got 130"},
      {"online.target_phi=[30]", "online.target_phi: expected as many values as online.target_theta (5)"},
      {"online.start=[20]", "online.start: expected a list of numbers in [0, 120] (deg) with exactly 2 elements"},
      {"online.oracle_accuracy=1.5", "online.oracle_accuracy: expected a number in [0, 1], got 1.5"},
      {"planner.limits.upper=50", "online.target_theta: expected angles inside planner.limits [5, 50] deg, or planner.limits.enforce: false, got 60"},
      {"online.ode_arm=true --set planner.limits.lower=0 --set online.start=[0,25]",
       "online.start: expected angles strictly inside (0, 120) deg, the ODE arm's joint limits, or online.ode_arm: false, got 0"},
      {"online.ode_arm=true --set planner.arm.fore_mass=2", "planner.arm.fore_mass: expected 1.5 (the ODE arm's, robots/bhattacharyya_2dof.urdf), or online.ode_arm: false"},
  };
  for (const BadPlanner& c : cases) {
    const fs::path out = scratch("bad_online") / "run";
    const CliResult r = cli("run " + kOnlineOracle + " --set " + c.set + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << c.set;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.set << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.set;
  }
}

}  // namespace
