// `bcisim regress` end to end, through the real executable, against the committed baselines
// (read only: updates go to scratch copies): an unchanged run passes with every value equal; a
// changed controller parameter fails and names the control metrics; a changed seed moves the
// exact figures while the means stay inside their noise; bad tolerance files and a missing
// --reason are bad input (exit 2) with nothing written; a killed --update leaves the old
// baselines or the new ones, never a mixture.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <cstdio>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;
using bcisim::cli_test::CliResult;
using bcisim::cli_test::slurp;
using nlohmann::json;

namespace {

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "regress";
const std::string kSuite = std::string(BCISIM_SOURCE_DIR) + "/scenarios/regression";
const std::string kBaselines = std::string(BCISIM_SOURCE_DIR) + "/results/baselines";

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CliResult regress(const std::string& args) {
  return bcisim::cli_test::run_bcisim("regress " + kSuite + " --baselines " + kBaselines + " " + args, kScratchRoot);
}

// The comparison of one metric path in regress.json.
const json* value_of(const json& report, const std::string& scenario, const std::string& path) {
  for (const json& s : report["scenarios"]) {
    if (s["scenario"] != scenario) continue;
    for (const json& v : s["values"])
      if (v["path"] == path) return &v;
  }
  return nullptr;
}

std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).generic_string()] = slurp(e.path());
  return files;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

TEST(Regress, AnUnchangedRunExitsZeroWithEveryValueEqual) {
  const fs::path out = scratch("same");
  const CliResult r = regress("--only plant --only synth --only closed_loop_mi_errp_oracle --all --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const json report = json::parse(slurp(out / "regress.json"));
  EXPECT_FALSE(report["regressed"].get<bool>());
  ASSERT_EQ(report["scenarios"].size(), 3u);
  std::size_t values = 0;
  for (const json& s : report["scenarios"]) {
    for (const json& v : s["values"]) {
      // The git revision changes with every commit: tolerances.yaml ignores it.
      if (v["path"] == "bcisim.revision") EXPECT_TRUE(v["verdict"] == "equal" || v["verdict"] == "ignored") << s["scenario"];
      else EXPECT_EQ(v["verdict"], "equal") << s["scenario"] << " " << v["path"];
      ++values;
    }
  }
  EXPECT_GT(values, 300u);
  // The synth baseline holds each EDF recording's digest; the closed loop has its noise tests.
  EXPECT_NE(value_of(report, "synth", "subjects[0].recording_sha256"), nullptr);
  EXPECT_NE(value_of(report, "synth", "files/s00/eeg.edf"), nullptr);
  // Its summary line: "N values: ..." (the verdicts of the values are checked above).
  const std::size_t line_at = r.out.find("closed_loop_mi_errp_oracle: ");
  ASSERT_NE(line_at, std::string::npos) << r.out;
  const std::string line = r.out.substr(line_at, r.out.find('\n', line_at) - line_at);
  std::size_t values_n = 0;
  ASSERT_EQ(std::sscanf(line.c_str(), "closed_loop_mi_errp_oracle: %zu values: ", &values_n), 1) << line;
  EXPECT_GT(values_n, 100u) << line;
  EXPECT_NE(r.out.find("4 significance tests -> ok"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("control.ess_pct.mean"), std::string::npos);
  EXPECT_NE(r.out.find("inside noise (p = 1,"), std::string::npos);
  EXPECT_EQ(r.out.find("  changed"), std::string::npos);  // no row with that verdict
  EXPECT_NE(slurp(out / "report.md").find("**No regression.**"), std::string::npos);
}

TEST(Regress, AChangedLambdaIsARegressionThatNamesTheControlMetrics) {
  const fs::path out = scratch("lambda");
  const CliResult r = regress("--only closed_loop_proposed_oracle --set controller.lambda=0.6 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  const json report = json::parse(slurp(out / "regress.json"));
  EXPECT_TRUE(report["regressed"].get<bool>());
  for (const char* metric : {"control.ess_pct.mean", "control.overshoot_pct.mean", "control.settling_s.mean", "control.success_pct"}) {
    const json* v = value_of(report, "closed_loop_proposed_oracle", metric);
    ASSERT_NE(v, nullptr) << metric;
    EXPECT_EQ((*v)["verdict"], "changed") << metric;
    EXPECT_TRUE((*v)["regression"].get<bool>()) << metric;
    EXPECT_NE(r.out.find(std::string("  ") + metric + " "), std::string::npos) << metric;
  }
  // The scenario file itself moved (lambda is in scenario.resolved.yaml).
  EXPECT_EQ((*value_of(report, "closed_loop_proposed_oracle", "files/scenario.resolved.yaml"))["verdict"], "changed");
  // One JUnit failure per regressed value, in a file that XML parsers read.
  std::size_t regressed = 0;
  for (const json& v : report["scenarios"][0]["values"]) regressed += v["regression"].get<bool>() ? 1 : 0;
  const std::string count = "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; t = E.parse(sys.argv[1]); "
                            "print(len(t.findall('.//testcase/failure')))\" " + (out / "junit.xml").string();
  FILE* pipe = popen(count.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buf[64] = {};
  ASSERT_NE(fgets(buf, sizeof buf, pipe), nullptr);
  ASSERT_EQ(pclose(pipe), 0);
  EXPECT_EQ(std::stoul(buf), regressed);
  EXPECT_NE(slurp(out / "report.md").find("**Regressed.**"), std::string::npos);
}

TEST(Regress, AChangedSeedMovesTheExactFiguresWhileTheMeansStayInsideTheirNoise) {
  const fs::path out = scratch("seed");
  const CliResult r = regress("--only closed_loop_proposed_oracle --set seed=7 --out " + out.string());
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;  // the exact comparison sees the moved figures
  const json report = json::parse(slurp(out / "regress.json"));
  const json& scenario = report["scenarios"][0];
  EXPECT_EQ((*value_of(report, "closed_loop_proposed_oracle", "control.ess_pct.mean"))["verdict"], "changed");
  ASSERT_EQ(scenario["significance"].size(), 4u);
  for (const json& s : scenario["significance"]) {
    EXPECT_EQ(s["verdict"], "inside noise") << s["metric"] << " p = " << s["p_value"];
    EXPECT_NE(s["baseline"], s["now"]) << s["metric"];
  }
  // Both verdicts on stdout, apart: the exact table says changed, the noise section inside noise.
  const std::size_t table = r.out.find("  control.ess_pct.mean ");
  const std::size_t noise = r.out.find("mean (significance, Welch)");
  ASSERT_NE(table, std::string::npos);
  ASSERT_NE(noise, std::string::npos);
  EXPECT_LT(table, noise);
  EXPECT_NE(r.out.substr(table, r.out.find('\n', table) - table).find("changed"), std::string::npos);
  EXPECT_NE(r.out.find("inside noise (p = ", noise), std::string::npos);
}

TEST(Regress, ABadToleranceFileIsBadInputWithItsPositionAndNothingIsWritten) {
  const fs::path dir = scratch("bad_tolerances");
  write(dir / "key.yaml", "tolerances:\n  - metric: control.ess_pct.mean\n    relativ: 0.1\n");
  write(dir / "negative.yaml", "tolerances:\n  - metric: control.ess_pct.mean\n    absolute: -1\n");
  const CliResult key = regress("--tolerances " + (dir / "key.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.err.find("key.yaml:3:5: tolerances[0].relativ: unknown key 'relativ' (did you mean 'relative'?)"), std::string::npos) << key.err;
  const CliResult negative = regress("--tolerances " + (dir / "negative.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("negative.yaml:3:15: tolerances[0].absolute: expected a number >= 0, got -1"), std::string::npos) << negative.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Regress, AnUpdateNeedsAReasonAndNoOverrides) {
  const fs::path dir = scratch("reason");
  fs::copy(kBaselines, dir / "baselines", fs::copy_options::recursive);
  const auto before = tree(dir / "baselines");
  const std::string common = "regress " + kSuite + " --baselines " + (dir / "baselines").string() + " --only plant --out " + (dir / "out").string();
  const CliResult no_reason = bcisim::cli_test::run_bcisim(common + " --update", kScratchRoot);
  EXPECT_EQ(no_reason.exit_code, 2);
  EXPECT_NE(no_reason.err.find("--update needs --reason TEXT"), std::string::npos) << no_reason.err;
  const CliResult with_set = bcisim::cli_test::run_bcisim(common + " --update --reason x --set seed=3", kScratchRoot);
  EXPECT_EQ(with_set.exit_code, 2);
  EXPECT_EQ(tree(dir / "baselines"), before);
  EXPECT_FALSE(fs::exists(dir / "out"));
  const CliResult unknown = regress("--only no_such_scenario --out " + (dir / "out").string());
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("(the suite: bhattacharyya_offline bhattacharyya_online_oracle bhattacharyya_planner closed_loop_mi_errp_oracle"), std::string::npos) << unknown.err;
}

TEST(Regress, AKilledUpdateLeavesTheOldBaselinesOrTheNewOnesNeverAMixture) {
  const fs::path dir = scratch("killed");
  const fs::path suite = dir / "suite";
  // Two fast scenarios; the shipped files are reached by absolute `extends`.
  const auto scenario = [&](const char* voltage) {
    write(suite / "plant.yaml", "extends: " + std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_plant.yaml\nname: p\nstep_response:\n  voltage: " +
                                    voltage + "\n");
    write(suite / "synth.yaml", "extends: " + std::string(BCISIM_SOURCE_DIR) +
                                    "/scenarios/rakshit2020_calibration.yaml\nname: s\nsubjects: {count: 1}\ncalibration: {repetitions: 2}\nseed: " +
                                    std::string(voltage) + "\n");
  };
  auto update = [&](const fs::path& baselines, const std::string& out) {
    return "regress " + suite.string() + " --baselines " + baselines.string() + " --out " + out + " --update --reason change";
  };
  scenario("1");
  ASSERT_EQ(bcisim::cli_test::run_bcisim(update(dir / "baselines", (dir / "out0").string()), kScratchRoot).exit_code, 0);
  const auto old_tree = tree(dir / "baselines");
  scenario("2");
  fs::copy(dir / "baselines", dir / "complete", fs::copy_options::recursive);
  ASSERT_EQ(bcisim::cli_test::run_bcisim(update(dir / "complete", (dir / "out1").string()), kScratchRoot).exit_code, 0);
  const auto new_tree = tree(dir / "complete");
  ASSERT_NE(old_tree, new_tree);

  int saw_old = 0, saw_new = 0;
  // Kills every 6 ms through the first 240 ms, then (on a loaded machine, where the update may
  // not finish that soon) later and later until one update has finished.
  for (int delay_ms = 0; delay_ms <= 240 || (saw_new == 0 && delay_ms <= 20000); delay_ms += delay_ms < 240 ? 6 : 250) {
    const std::string out = (dir / ("out_k" + std::to_string(delay_ms))).string();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string cmd = std::string(BCISIM_CLI) + " " + update(dir / "baselines", out) + " >/dev/null 2>&1";
      execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    // What a reader finds now (a leftover baselines.partial is allowed: the next regress removes it).
    const auto now = tree(dir / "baselines");
    ASSERT_TRUE(now == old_tree || now == new_tree) << "a mixture after a kill at " << delay_ms << " ms";
    if (now == old_tree) {
      ++saw_old;
    } else {
      ++saw_new;
      fs::remove_all(dir / "baselines");  // back to the old tree for the next attempt
      for (const auto& [rel, bytes] : old_tree) write(dir / "baselines" / rel, bytes);
    }
    fs::remove_all(dir / "baselines.partial");
  }
  EXPECT_GT(saw_old, 0);
  EXPECT_GT(saw_new, 0) << "no kill came late enough to let the update finish; the test saw only one side";
}
