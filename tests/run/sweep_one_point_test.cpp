// A sweep run one point at a time (issue 18), as Slurm job arrays and GNU parallel run it:
// `bcisim sweep FILE ... --out DIR --plan` writes the plan (DIR/sweep.json, DIR/points.txt) and
// runs nothing; `bcisim sweep --out DIR --point N` / `--points A-B` runs those points, from any
// folder, skipping complete ones; `bcisim sweep --collect DIR` writes sweep.csv and sweep.json,
// byte-identical to a local `bcisim sweep -j 2`, or lists what is missing (exit 1). And
// `bcisim cache warm`, with two processes filling one calibration cache at once.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;
using namespace bcisim::cli_test;

namespace {

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "sweep_one_point";
const std::string kSource = BCISIM_SOURCE_DIR;
const std::string kPlant = kSource + "/scenarios/regression/plant.yaml";
const std::string kGrid = "--grid analysis.gain=0.5,1,2,3";

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// bcisim with shell words `args`, its working folder `cwd`.
CliResult bcisim_in(const fs::path& cwd, const std::string& args) { return run_bcisim(args, kScratchRoot, cwd); }

// Every regular file under `dir` (relative path -> bytes), leaving out the logs.
std::map<std::string, std::string> outputs_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).generic_string();
    if (e.is_regular_file() && rel.rfind("logs/", 0) != 0) files[rel] = slurp(e.path());
  }
  return files;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST(SweepOnePoint, PlanWritesThePointsAndTheirExactRunCommandsAndRunsNothing) {
  const fs::path dir = scratch("plan");
  const CliResult r = bcisim_in(dir, "sweep " + kPlant + " " + kGrid + " --out s --plan");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("4 points planned in s"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(dir / "s" / "points"));
  EXPECT_FALSE(fs::exists(dir / "s" / "sweep.csv"));
  const auto plan = nlohmann::json::parse(slurp(dir / "s" / "sweep.json"));
  ASSERT_EQ(plan["points"].size(), 4u);
  for (const auto& p : plan["points"]) EXPECT_EQ(p["status"], "planned");
  EXPECT_EQ(plan["working_directory"], fs::canonical(dir).string());
  EXPECT_EQ(plan["summary"]["planned"], 4);

  // points.txt: "<index>\t<command>", the command runnable as it is, from anywhere.
  const std::vector<std::string> lines = lines_of(slurp(dir / "s" / "points.txt"));
  ASSERT_EQ(lines.size(), 4u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].substr(0, lines[i].find('\t')), std::to_string(i));
    EXPECT_NE(lines[i].find(" run " + kPlant + " --jobs 1 --set analysis.gain="), std::string::npos) << lines[i];
    EXPECT_NE(lines[i].find(" --out " + fs::absolute(dir / "s" / "points").string() + "/00" + std::to_string(i) + "_analysis.gain="),
              std::string::npos)
        << lines[i];
  }
  const std::string command = lines[2].substr(lines[2].find('\t') + 1);
  ASSERT_EQ(std::system(("cd / && " + command + " >/dev/null 2>&1").c_str()), 0) << command;
  EXPECT_TRUE(fs::is_regular_file(dir / "s" / "points" / "002_analysis.gain=2" / "metrics.json"));

  // A grid value that needs quoting in a shell is quoted so that the shell gives it back.
  const CliResult q = bcisim_in(dir, "sweep " + kPlant + " --set \"name=it's\" --grid \"description=a b,c\" --out q --plan");
  ASSERT_EQ(q.exit_code, 0) << q.err;
  const std::vector<std::string> quoted = lines_of(slurp(dir / "q" / "points.txt"));
  ASSERT_EQ(quoted.size(), 2u);
  EXPECT_NE(quoted[0].find(" --set 'name=it'\\''s' --set 'description=a b' "), std::string::npos) << quoted[0];
  EXPECT_NE(quoted[1].find(" --set description=c "), std::string::npos) << quoted[1];
  ASSERT_EQ(std::system((quoted[0].substr(quoted[0].find('\t') + 1) + " >/dev/null 2>&1").c_str()), 0);
  EXPECT_NE(slurp(dir / "q" / "points" / "000_description=a_b" / "scenario.resolved.yaml").find("name: \"it's\""), std::string::npos);
}

TEST(SweepOnePoint, PointsRunFromAnyFolderThenCollectGiveTheLocalSweepsBytes) {
  const fs::path dir = scratch("collect");
  // The scenario by a relative path, as a user in a project folder gives it.
  const std::string scenario = fs::relative(kPlant, dir).string();
  const CliResult ref = bcisim_in(dir, "sweep " + scenario + " " + kGrid + " --out local -j 2");
  ASSERT_EQ(ref.exit_code, 0) << ref.err;

  // Planned with a relative scenario path; two workers started at once from another folder.
  ASSERT_EQ(bcisim_in(dir, "sweep " + scenario + " " + kGrid + " --out remote --plan").exit_code, 0);
  const fs::path elsewhere = scratch("collect_elsewhere");
  const std::string sweep_dir = (dir / "remote").string();
  const pid_t a = start_bcisim({"sweep", "--out", sweep_dir, "--points", "0-1"}, elsewhere / "a.out", elsewhere / "a.err");
  const pid_t b = start_bcisim({"sweep", "--out", sweep_dir, "--points", "2-3"}, elsewhere / "b.out", elsewhere / "b.err");
  EXPECT_EQ(wait_for(a), 0) << slurp(elsewhere / "a.err");
  EXPECT_EQ(wait_for(b), 0) << slurp(elsewhere / "b.err");
  EXPECT_NE(slurp(elsewhere / "a.out").find("sweep points 0-1 of 4: 2 run, 0 already complete, 0 failed"), std::string::npos);

  const CliResult collected = bcisim_in(elsewhere, "sweep --collect " + sweep_dir);
  ASSERT_EQ(collected.exit_code, 0) << collected.err;
  EXPECT_EQ(slurp(dir / "remote" / "sweep.csv"), slurp(dir / "local" / "sweep.csv"));
  EXPECT_EQ(slurp(dir / "remote" / "sweep.json"), slurp(dir / "local" / "sweep.json"));  // the planning folder is gone from it
  auto remote = outputs_of(dir / "remote");
  remote.erase("points.txt");
  EXPECT_EQ(remote, outputs_of(dir / "local"));  // every point's every file
  // The table printed is the local sweep's (but for where the files are).
  EXPECT_EQ(collected.out.substr(0, collected.out.find("(")), ref.out.substr(0, ref.out.find("(")));
}

TEST(SweepOnePoint, ACompletePointIsSkippedAStaleOneRecomputedAndCollectNamesWhatIsMissing) {
  const fs::path dir = scratch("skip");
  ASSERT_EQ(bcisim_in(dir, "sweep " + kPlant + " " + kGrid + " --out s --plan").exit_code, 0);
  ASSERT_EQ(bcisim_in(dir, "sweep --out s --point 1").exit_code, 0);
  const fs::path point = dir / "s" / "points" / "001_analysis.gain=1";
  const auto written = fs::last_write_time(point / "metrics.json");
  const CliResult again = bcisim_in(dir, "sweep --out s --point 1");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("point 001_analysis.gain=1 is complete, not re-run"), std::string::npos) << again.err;
  EXPECT_NE(again.out.find("0 run, 1 already complete"), std::string::npos) << again.out;
  EXPECT_EQ(fs::last_write_time(point / "metrics.json"), written);

  // Collect before the others ran: each missing point named, exit 1, no sweep.csv, the plan kept.
  const CliResult early = bcisim_in(dir, "sweep --collect s");
  EXPECT_EQ(early.exit_code, 1);
  EXPECT_NE(early.err.find("3 of 4 points of s are not complete"), std::string::npos) << early.err;
  for (const char* missing : {"000_analysis.gain=0.5 (not run, or still running)", "002_analysis.gain=2", "003_analysis.gain=3"})
    EXPECT_NE(early.err.find(missing), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(dir / "s" / "sweep.csv"));
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "s" / "sweep.json"))["points"][0]["status"], "planned");

  // A point directory of another scenario (the file changed since) is recomputed.
  std::ofstream(point / "scenario.resolved.yaml", std::ios::app) << "# edited\n";
  const CliResult stale = bcisim_in(dir, "sweep --out s --point 1");
  EXPECT_EQ(stale.exit_code, 0) << stale.err;
  EXPECT_NE(stale.err.find("holds a run of another scenario; recomputing it"), std::string::npos) << stale.err;
  EXPECT_NE(stale.out.find("1 run, 0 already complete"), std::string::npos) << stale.out;
}

TEST(SweepOnePoint, AFailedPointIsRecordedAndCollectedAsALocalSweepReportsIt) {
  // The decoders experiment refuses more instances than repetitions when it runs (exit 1).
  const fs::path dir = scratch("failed");
  const std::string args = kSource + "/scenarios/rakshit2020_decoders.yaml --set calibration.repetitions=2 --grid evaluation.instances=3,4 --metrics p300";
  ASSERT_EQ(bcisim_in(dir, "sweep " + args + " --out local -j 2").exit_code, 1);
  ASSERT_EQ(bcisim_in(dir, "sweep " + args + " --out s --plan").exit_code, 0);
  const CliResult worker = bcisim_in(dir, "sweep --out s --point 0");
  EXPECT_EQ(worker.exit_code, 1);
  EXPECT_EQ(slurp(dir / "s" / "logs" / "000_evaluation.instances=3.failed"), "evaluation.instances exceeds calibration.repetitions\n");
  // Point 1 not run yet: collect waits for it.
  EXPECT_EQ(bcisim_in(dir, "sweep --collect s").exit_code, 1);
  EXPECT_FALSE(fs::exists(dir / "s" / "sweep.csv"));
  EXPECT_EQ(bcisim_in(dir, "sweep --out s --point 1").exit_code, 1);
  const CliResult collected = bcisim_in(dir, "sweep --collect s");
  EXPECT_EQ(collected.exit_code, 1);
  EXPECT_NE(collected.err.find("point 000_evaluation.instances=3 failed: evaluation.instances exceeds calibration.repetitions"), std::string::npos)
      << collected.err;
  EXPECT_EQ(slurp(dir / "s" / "sweep.csv"), slurp(dir / "local" / "sweep.csv"));
  EXPECT_EQ(slurp(dir / "s" / "sweep.json"), slurp(dir / "local" / "sweep.json"));
}

TEST(SweepOnePoint, BadRequestsAreRefusedWithWhereAndWhatAndWriteNothing) {
  const fs::path dir = scratch("bad");
  ASSERT_EQ(bcisim_in(dir, "sweep " + kPlant + " " + kGrid + " --out s --plan").exit_code, 0);
  const auto before = outputs_of(dir / "s");
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"sweep --out s --point 4", "--point:1:1: --point/--points: expected points of the plan, 0-3 (4 points), got '4'"},
           {"sweep --out s --points 3-1", "expected a range A-B with A <= B, got '3-1'"},
           {"sweep --out s --points x", "expected a point index N or a range A-B (0-based), got 'x'"},
           {"sweep --out s --point 1 --points 1-2", "excludes"},
           {"sweep " + kPlant + " --collect s", "--collect DIR reads everything from DIR/sweep.json: give it alone"},
           {"sweep --out s --point 1 " + kGrid, "--grid, --set and --metrics go with a scenario FILE"},
           {"sweep --out s", "a scenario FILE is required"},
           {"sweep " + kPlant + " " + kGrid + " --out s --plan --point 1", "--plan runs nothing and --point runs points"},
           {"sweep --out nowhere --point 0", "nowhere/sweep.json: no sweep plan here: run `bcisim sweep FILE [--grid ...] --out nowhere --plan` first"},
       }) {
    SCOPED_TRACE(c.args);
    const CliResult r = bcisim_in(dir, c.args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  EXPECT_EQ(outputs_of(dir / "s"), before);
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  // A damaged plan is located in its file.
  std::ofstream(dir / "s" / "sweep.json") << "{\n  \"scenario\": \"x.yaml\",\n  \"grid\": [oops]\n}\n";
  const CliResult damaged = bcisim_in(dir, "sweep --out s --point 0");
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find("s/sweep.json:3:"), std::string::npos) << damaged.err;
  std::ofstream(dir / "s" / "sweep.json") << "{\"scenario\": \"x.yaml\", \"set\": [], \"metrics\": [], \"grid\": []}\n";
  const CliResult no_grid = bcisim_in(dir, "sweep --collect s");
  EXPECT_EQ(no_grid.exit_code, 2);
  EXPECT_NE(no_grid.err.find("s/sweep.json:1:1: grid: expected a list of {key, values}"), std::string::npos) << no_grid.err;
}

// The calibration cache filled by `bcisim cache warm`, by one process and by two at once.
TEST(CacheWarm, TwoWorkersWarmingOneCacheAtOnceEndWithTheBytesOfOneAndATruncatedEntryIsRecomputed) {
  const fs::path dir = scratch("warm");
  // Real SSVEP and MI decoders (P300 an oracle twin), two subjects, a two-point lambda grid: the
  // controller's lambda shapes no calibration, so the points share the subjects' entries.
  const std::vector<std::string> args = {"cache", "warm", kSource + "/scenarios/rakshit2020_proposed.yaml", "--set", "subjects.count=2",
                                         "--set", "calibration.repetitions=7", "--set", "decoders.pso.iterations=5", "--set",
                                         "online.p300_source=oracle", "--grid", "controller.lambda=0.1,0.5", "-j", "1"};
  std::string words;
  for (const std::string& a : args) words += " '" + a + "'";
  const auto warm_into = [&](const fs::path& cache) {
    ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
    CliResult r = bcisim_in(dir, words);
    ::unsetenv("BCISIM_CACHE_DIR");
    return r;
  };
  const CliResult alone = warm_into(dir / "alone");
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_NE(alone.out.find("2 points need 2 subject calibrations: 2 calibrated now, 0 already cached, 0 failed"), std::string::npos) << alone.out;
  const auto want = outputs_of(dir / "alone");
  EXPECT_EQ(want.size(), 4u);  // 2 subjects x (ssvep, mi)
  const CliResult again = warm_into(dir / "alone");
  EXPECT_NE(again.out.find("0 calibrated now, 2 already cached"), std::string::npos) << again.out;
  EXPECT_EQ(again.err, "");

  // Two processes, one cache, at once: both succeed, and the cache holds the bytes of one.
  const fs::path shared = dir / "shared";
  ::setenv("BCISIM_CACHE_DIR", shared.c_str(), 1);
  const pid_t a = start_bcisim(args, dir / "a.out", dir / "a.err");
  const pid_t b = start_bcisim(args, dir / "b.out", dir / "b.err");
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(wait_for(a), 0) << slurp(dir / "a.err");
  EXPECT_EQ(wait_for(b), 0) << slurp(dir / "b.err");
  EXPECT_EQ(slurp(dir / "a.err") + slurp(dir / "b.err"), "");  // neither saw a half-written entry
  EXPECT_EQ(outputs_of(shared), want);                           // and no temporary file is left

  // A truncated entry: reported on stderr, recomputed, the same bytes again.
  const fs::path entry = shared / want.begin()->first;
  const std::string whole = slurp(entry);
  std::ofstream(entry, std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() / 2);
  const CliResult repaired = warm_into(shared);
  EXPECT_EQ(repaired.exit_code, 0);
  EXPECT_NE(repaired.err.find("bcisim: calibration cache: " + entry.string() + ": "), std::string::npos) << repaired.err;
  EXPECT_NE(repaired.err.find("; recalibrating"), std::string::npos) << repaired.err;
  EXPECT_NE(repaired.out.find("1 calibrated now, 1 already cached"), std::string::npos) << repaired.out;
  EXPECT_EQ(outputs_of(shared), want);

  // A run of a point reads the warmed entries: it rewrites none of them.
  std::map<std::string, fs::file_time_type> times;
  for (const auto& [name, bytes] : want) times[name] = fs::last_write_time(shared / name);
  ::setenv("BCISIM_CACHE_DIR", shared.c_str(), 1);
  const CliResult run = bcisim_in(dir, "run " + kSource + "/scenarios/rakshit2020_proposed.yaml --set subjects.count=2 --set calibration.repetitions=7 "
                                        "--set decoders.pso.iterations=5 --set online.p300_source=oracle --set controller.lambda=0.5 "
                                        "--set task.trials=1 --set arm.kind=none --out run");
  ::unsetenv("BCISIM_CACHE_DIR");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  for (const auto& [name, time] : times) EXPECT_EQ(fs::last_write_time(shared / name), time) << name;

  // A scenario that calibrates nothing says so.
  const CliResult nothing = bcisim_in(dir, "cache warm " + kPlant);
  EXPECT_EQ(nothing.exit_code, 0) << nothing.err;
  EXPECT_NE(nothing.out.find("calibrates nothing into the cache"), std::string::npos) << nothing.out;
}
