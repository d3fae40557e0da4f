// What a command may do to what is already on disk, and what it does when it is interrupted
// (issue 11, items 1 and 5), through the real executable:
//   - --out replaces only an earlier output of the same command (and says so); an unrelated
//     folder or a file is refused with exit 2 and left as it was, unless --force;
//   - SIGTERM (as a scheduler sends it, to the parent alone) stops a run, a sweep and its child
//     runs, and a regress, leaves nothing incomplete, says so in one line and exits 143.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;
using namespace bcisim::cli_test;

namespace {

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "cli_safety";
const std::string kSource = BCISIM_SOURCE_DIR;
const std::string kPlant = kSource + "/scenarios/rakshit2020_plant.yaml";

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

CliResult cli(const std::string& args) { return run_bcisim(args, kScratchRoot); }

}  // namespace

TEST(OutputSafety, AFolderHoldingOtherFilesIsRefusedAndKept) {
  const fs::path dir = scratch("notes");
  write(dir / "out" / "notes.txt", "my notes");
  const CliResult r = cli("run " + kPlant + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds notes.txt, which no bcisim run writes; refusing to replace it"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "out" / "notes.txt"), "my notes");
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "out.partial"));
  // --force replaces it, and says so.
  const CliResult forced = cli("run " + kPlant + " --out " + (dir / "out").string() + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("--force"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "notes.txt"));
}

TEST(OutputSafety, ARegularFileIsRefusedAndKept) {
  const fs::path dir = scratch("file");
  write(dir / "results.txt", "precious");
  const CliResult r = cli("run " + kPlant + " --out " + (dir / "results.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a regular file"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir / "results.txt"), "precious");
}

TEST(OutputSafety, AnEarlierRunIsReplacedWithANote) {
  const fs::path dir = scratch("earlier");
  ASSERT_EQ(cli("run " + kPlant + " --out " + (dir / "out").string()).exit_code, 0);
  const CliResult again = cli("run " + kPlant + " --out " + (dir / "out").string());
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("replacing the earlier run there"), std::string::npos) << again.err;
  // An empty folder is fine, silently.
  fs::create_directories(dir / "empty");
  const CliResult empty = cli("run " + kPlant + " --out " + (dir / "empty").string());
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_EQ(empty.err.find("replacing"), std::string::npos);
}

TEST(OutputSafety, SynthEvaluateSweepAndRegressRefuseAnUnrelatedFolderToo) {
  const fs::path dir = scratch("commands");
  write(dir / "out" / "notes.txt", "keep");
  const std::string out = " --out " + (dir / "out").string();
  const CliResult synth = cli("synth " + kSource + "/scenarios/regression/synth.yaml" + out);
  EXPECT_EQ(synth.exit_code, 2) << synth.err;
  const CliResult evaluate = cli("evaluate " + kSource + "/scenarios/regression/decoders.yaml" + out);
  EXPECT_EQ(evaluate.exit_code, 2) << evaluate.err;
  const CliResult sweep = cli("sweep " + kPlant + " --grid analysis.gain=1,2" + out);
  EXPECT_EQ(sweep.exit_code, 2);
  EXPECT_NE(sweep.err.find("holds notes.txt, which no bcisim sweep writes"), std::string::npos) << sweep.err;
  const CliResult regress = cli("regress " + kSource + "/scenarios/regression --baselines " + kSource + "/results/baselines --only plant" + out);
  EXPECT_EQ(regress.exit_code, 2);
  EXPECT_NE(regress.err.find("holds notes.txt, which no bcisim regress writes"), std::string::npos) << regress.err;
  EXPECT_EQ(slurp(dir / "out" / "notes.txt"), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()), 1);
  // A sweep folder is a sweep's: a second sweep into it resumes.
  const CliResult first = cli("sweep " + kPlant + " --grid analysis.gain=1,2 --out " + (dir / "sweep").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const CliResult resumed = cli("sweep " + kPlant + " --grid analysis.gain=1,2 --out " + (dir / "sweep").string());
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("2 of 2 points already complete"), std::string::npos) << resumed.err;
}

TEST(Interrupts, ASigtermStopsARunThatLeavesNothingAndSaysSo) {
  const fs::path dir = scratch("run");
  // Twenty subjects (about 10 s here at -j 2 since issue 16's physics; the regression scenario's
  // three took 2.6 s, too close to the signal).
  const pid_t pid = start_bcisim({"run", kSource + "/scenarios/regression/closed_loop_proposed_oracle.yaml", "--set", "subjects.count=20",
                                  "--out", (dir / "out").string()},
                                 dir / "stdout", dir / "stderr");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // well inside its ~10 s
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  EXPECT_EQ(wait_for(pid), 143);
  const std::string err = slurp(dir / "stderr");
  EXPECT_NE(err.find("interrupted by SIGTERM: the run stopped and its partial output"), std::string::npos) << err;
  EXPECT_NE(err.find("nothing was written to"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_FALSE(fs::exists(dir / "out.partial"));
}

TEST(Interrupts, ASigtermToASweepStopsItsChildrenKeepsCompletePointsAndResumes) {
  const fs::path dir = scratch("sweep");
  const fs::path out = dir / "interrupted_sweep";
  // Three closed loops of 40, 60 and 80 trials (a few seconds each here), two at a time. The
  // signal comes as soon as a child run is seen (polled), so the sweep is still running then
  // however fast the machine; a fixed wait of 2 s outlived the whole sweep once issue 16 made the
  // physics cheaper.
  const std::vector<std::string> args = {"sweep", kSource + "/scenarios/regression/closed_loop_mi_errp_oracle.yaml", "--grid",
                                         "subjects.count=10,15,20", "--set", "task.trials=4", "--out", out.string(), "-j", "2"};
  const pid_t pid = start_bcisim(args, dir / "stdout", dir / "stderr");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (processes_with(out.string() + "/points") == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));   // the children are under way
  ASSERT_GT(processes_with(out.string() + "/points"), 0) << "no child run was running";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);  // the parent alone, as a scheduler does
  EXPECT_EQ(wait_for(pid), 143);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(processes_with(out.string() + "/points"), 0) << "child runs were left running";
  const std::string err = slurp(dir / "stderr");
  EXPECT_NE(err.find("sweep: interrupted by SIGTERM: "), std::string::npos) << err;
  EXPECT_NE(err.find("Run the same command again to resume."), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out / "sweep.csv"));
  for (const auto& e : fs::directory_iterator(out / "points")) {
    EXPECT_FALSE(e.path().string().ends_with(".partial")) << e.path();
    EXPECT_TRUE(fs::exists(e.path() / "metrics.json")) << e.path();
  }
  // The same command finishes the sweep.
  std::string words;
  for (const std::string& a : args) words += " '" + a + "'";
  const CliResult resumed = cli(words);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(out / "sweep.csv"));
}

TEST(Interrupts, ASigtermToRegressStopsItsRunsAndWritesNoReportOrBaseline) {
  const fs::path dir = scratch("regress");
  fs::copy(kSource + "/results/baselines", dir / "baselines", fs::copy_options::recursive);
  // The decoders scenario (about 9 s): the closed loops are now too quick for the signal at 1.5 s.
  const pid_t pid = start_bcisim({"regress", kSource + "/scenarios/regression", "--baselines", (dir / "baselines").string(), "--only",
                                  "decoders", "--out", (dir / "out").string(), "--update", "--reason", "x"},
                                 dir / "stdout", dir / "stderr");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  EXPECT_EQ(wait_for(pid), 143);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(processes_with((dir / "out").string() + "/runs"), 0);
  const std::string err = slurp(dir / "stderr");
  EXPECT_NE(err.find("regress: interrupted by SIGTERM: the runs were stopped; no report was written and the baselines were not touched"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.md"));
  EXPECT_EQ(slurp(dir / "baselines" / "CHANGES.md"), slurp(kSource + "/results/baselines/CHANGES.md"));
}
