// Crash-consistent output (issue 17, item 3), through the real executable: `bcisim run`, `synth`,
// `evaluate` and `sweep` are killed with SIGKILL (which nothing can catch or clean up after) at
// a spread of moments during a run, and every time
//   - the output directory is either absent or complete and byte-identical to an uninterrupted
//     run's (every file, every byte); only "<out>.partial" may be left beside it;
//   - the next run of the same command succeeds, removes "<out>.partial" and writes the same bytes;
//   - a killed sweep, run again, resumes and writes a sweep.csv byte-identical to an
//     uninterrupted sweep's; and killing the sweep's parent alone leaves no child running.
// The kill moments are spread over 1.2 times the uninterrupted run's duration, measured first,
// so the spread covers start-up, computing, writing and the rename whatever the machine's speed.
// A run's duration varies with the machine's load (ctest runs other tests beside this one), so
// the estimate follows the shortest run seen, and when fewer than half the kills landed before
// the end, further kills are spread over 0.9 of that shortest run until half have (KillSpread).
// Timing decides where each kill lands, not what is checked: every landing must pass.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "tests/run/cli_process.hpp"

namespace fs = std::filesystem;
using namespace bcisim::cli_test;

namespace {

const fs::path kScratchRoot = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "kill_survival";
const std::string kSource = BCISIM_SOURCE_DIR;
constexpr int kKillPoints = 12;  // per command

fs::path scratch(const std::string& name) {
  const fs::path dir = kScratchRoot / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Every regular file under `dir`, by relative path, with its bytes.
std::map<std::string, std::string> tree_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).generic_string()] = slurp(e.path());
  return files;
}

// Which files differ, for the failure message.
std::string differences(const std::map<std::string, std::string>& want, const std::map<std::string, std::string>& got) {
  std::string out;
  for (const auto& [name, bytes] : want) {
    const auto it = got.find(name);
    if (it == got.end()) out += " missing:" + name;
    else if (it->second != bytes) out += " differs:" + name;
  }
  for (const auto& [name, bytes] : got)
    if (!want.contains(name)) out += " extra:" + name;
  return out;
}

// The command in its own process group (so that a test can kill the group, as a scheduler's
// cgroup kill does), stdout and stderr to files.
pid_t start_in_group(const std::vector<std::string>& args, const fs::path& log_dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    std::FILE* out = std::freopen((log_dir / "stdout").c_str(), "w", stdout);
    std::FILE* err = std::freopen((log_dir / "stderr").c_str(), "w", stderr);
    if (out == nullptr || err == nullptr) ::_exit(126);
    std::vector<std::string> copy = args;
    std::string exe = BCISIM_CLI;
    std::vector<char*> argv{exe.data()};
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here, so the group exists before the test may signal it
  return pid;
}

std::string shell_words(const std::vector<std::string>& args) {
  std::string words;
  for (const std::string& a : args) words += " '" + a + "'";
  return words;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Reference {
  std::map<std::string, std::string> files;
  double seconds = 0.0;
};

// The uninterrupted run: its output and how long it took.
Reference reference_run(const std::vector<std::string>& args_without_out, const fs::path& out, const fs::path& dir) {
  std::vector<std::string> args = args_without_out;
  args.insert(args.end(), {"--out", out.string()});
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = run_bcisim(shell_words(args), dir);
  Reference ref;
  ref.seconds = seconds_since(start);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ref.files = tree_of(out);
  EXPECT_FALSE(ref.files.empty());
  return ref;
}

// Where the kills land. Moments k = 0..kKillPoints-1 are spread over (0, 1.2 T]: the first ones
// land in start-up, the last ones at or after the end (then the run has finished and its output
// must be complete). T is the shortest duration seen (the reference run's, then every run that
// ended on its own before its kill). If fewer than half the kills interrupted a run, up to
// kKillPoints more are spread over (0, 0.9 T], so that a machine which got faster during the test
// (a load that went away) still has most kills inside a run.
class KillSpread {
 public:
  explicit KillSpread(double reference_s) : shortest_s_(reference_s) {}
  bool another() const { return tried_ < kKillPoints || (interrupted_ < kKillPoints / 2 && tried_ < 2 * kKillPoints); }
  std::chrono::microseconds next_moment() const {
    const double fraction = tried_ < kKillPoints ? 1.2 * (tried_ + 1) / kKillPoints : 0.9 * (tried_ - kKillPoints + 1) / kKillPoints;
    return std::chrono::microseconds(static_cast<long long>(1e6 * fraction * shortest_s_));
  }
  // One kill tried: whether it interrupted the run, or else the run's own duration.
  void record(bool interrupted, double run_s) {
    ++tried_;
    if (interrupted) ++interrupted_;
    else shortest_s_ = std::min(shortest_s_, run_s);
  }
  int tried() const { return tried_; }
  int interrupted() const { return interrupted_; }

 private:
  double shortest_s_;
  int tried_ = 0;
  int interrupted_ = 0;
};

// Waits until `deadline` for `pid` to end; its exit code if it ended (reaped), else nothing.
std::optional<int> ended_before(pid_t pid, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
    }
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

// Starts `args` in its own group and kills it (the group, or the leader alone) at the spread's
// next moment unless it ended first. Records the landing; returns the exit code.
int start_and_kill(KillSpread& spread, const std::vector<std::string>& args, const fs::path& dir, bool whole_group) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = start_in_group(args, dir);
  const std::optional<int> ended = ended_before(pid, start + spread.next_moment());
  if (ended) {
    spread.record(false, seconds_since(start));
    return *ended;
  }
  ::kill(whole_group ? -pid : pid, SIGKILL);
  const int code = wait_for(pid);
  spread.record(code == 128 + SIGKILL, seconds_since(start));
  return code;
}

// Kills `args --out out` with SIGKILL at kKillPoints moments; after each, checks the contract,
// then reruns and checks the rerun. `with_earlier_run`: out holds a complete earlier run when
// the killed run starts (the replace case), else nothing.
void kill_at_many_points(const std::string& name, const std::vector<std::string>& args_without_out, bool with_earlier_run,
                         const std::map<std::string, std::string>& env = {}) {
  for (const auto& [key, value] : env) ::setenv(key.c_str(), value.c_str(), 1);
  const fs::path dir = scratch(name);
  const fs::path out = dir / "out";
  const fs::path partial = dir / "out.partial";
  const Reference ref = reference_run(args_without_out, dir / "reference", dir);
  std::vector<std::string> args = args_without_out;
  args.insert(args.end(), {"--out", out.string()});
  KillSpread spread(ref.seconds);
  while (spread.another()) {
    SCOPED_TRACE(name + ": kill point " + std::to_string(spread.tried() + 1));
    if (with_earlier_run) {
      fs::remove_all(out);
      fs::copy(dir / "reference", out, fs::copy_options::recursive);
    }
    const int code = start_and_kill(spread, args, dir, true);
    if (code != 128 + SIGKILL) {
      EXPECT_EQ(code, 0) << "the run ended on its own, so it must have succeeded: " << slurp(dir / "stderr");
    }

    // Absent, or complete and right; nothing else beside it but out.partial.
    if (fs::exists(out)) {
      const auto got = tree_of(out);
      EXPECT_EQ(got, ref.files) << "the output after a kill is not the uninterrupted run's:" << differences(ref.files, got);
    } else {
      EXPECT_NE(code, 0) << "a run that finished left no output";
    }
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string entry = e.path().filename().string();
      EXPECT_TRUE(entry == "out" || entry == "out.partial" || entry == "reference" || entry == "stdout" || entry == "stderr" ||
                  entry.starts_with("stderr."))
          << "unexpected " << entry;
    }
    // The next run cleans up and writes the same bytes.
    const CliResult again = run_bcisim(shell_words(args) + " --force", dir);
    EXPECT_EQ(again.exit_code, 0) << again.err;
    EXPECT_FALSE(fs::exists(partial)) << "the next run left " << partial;
    const auto rerun = tree_of(out);
    EXPECT_EQ(rerun, ref.files) << "the run after a kill differs:" << differences(ref.files, rerun);
    fs::remove_all(out);
  }
  // The spread must have interrupted most runs, or it tested nothing.
  EXPECT_GE(spread.interrupted(), kKillPoints / 2) << "most of the " << spread.tried() << " kills came after the run had ended";
  std::printf("%s: %d kill points, %d interrupted a run\n", name.c_str(), spread.tried(), spread.interrupted());
  for (const auto& [key, value] : env) ::unsetenv(key.c_str());
}

}  // namespace

TEST(KillSurvival, ARunKilledAnywhereLeavesNothingOrTheCompleteOutput) {
  kill_at_many_points("run", {"run", kSource + "/scenarios/regression/plant.yaml"}, false);
}

TEST(KillSurvival, ARunKilledWhileReplacingAnEarlierRunLeavesOneOfTheTwoComplete) {
  kill_at_many_points("run_replacing", {"run", kSource + "/scenarios/regression/plant.yaml"}, true);
}

TEST(KillSurvival, SynthKilledWhileWritingEdfLeavesNothingOrTheCompleteRecordings) {
  kill_at_many_points("synth", {"synth", kSource + "/scenarios/regression/synth.yaml"}, false);
}

TEST(KillSurvival, EvaluateKilledWhileCalibratingLeavesNothingOrTheCompleteOutputAndAUsableCache) {
  // Its own calibration cache, emptied, so the killed runs write cache entries too: an entry
  // cut short by the kill must not be trusted by the rerun (whose bytes are compared).
  const fs::path cache = scratch("evaluate_cache");
  kill_at_many_points("evaluate", {"evaluate", kSource + "/scenarios/regression/bhattacharyya_offline.yaml", "--set", "subjects.count=2"},
                      false, {{"BCISIM_CACHE_DIR", cache.string()}});
}

TEST(KillSurvival, AKilledSweepResumesToTheSameSweepCsvAndLeavesNoChildRunning) {
  const fs::path dir = scratch("sweep");
  const std::vector<std::string> base = {"sweep", kSource + "/scenarios/regression/plant.yaml", "--grid", "analysis.gain=0.5,1,2,3", "-j", "2"};
  std::vector<std::string> ref_args = base;
  ref_args.insert(ref_args.end(), {"--out", (dir / "reference").string()});
  const auto start = std::chrono::steady_clock::now();
  const CliResult ref = run_bcisim(shell_words(ref_args), dir);
  const double reference_s = seconds_since(start);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const std::string want_csv = slurp(dir / "reference" / "sweep.csv");
  ASSERT_FALSE(want_csv.empty());

  const fs::path out = dir / "out";
  std::vector<std::string> args = base;
  args.insert(args.end(), {"--out", out.string()});
  KillSpread spread(reference_s);
  while (spread.another()) {
    const int k = spread.tried();
    SCOPED_TRACE("sweep: kill point " + std::to_string(k + 1));
    fs::remove_all(out);
    // Even kill points: the whole group (a scheduler's cgroup kill). Odd: the parent alone,
    // after which its children must not go on writing into the sweep (they are told by the
    // kernel that their parent died, and stop as they do on SIGTERM).
    const int code = start_and_kill(spread, args, dir, k % 2 == 0);
    if (code != 128 + SIGKILL) {
      EXPECT_EQ(code, 0) << "the sweep ended on its own, so it must have succeeded: " << slurp(dir / "stderr");
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (processes_with(out.string() + "/points") > 0 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(processes_with(out.string() + "/points"), 0) << "child runs outlived their killed sweep";
    // Every point directory there is complete (a killed child leaves only a .partial).
    if (fs::exists(out / "points")) {
      for (const auto& e : fs::directory_iterator(out / "points")) {
        if (!e.path().string().ends_with(".partial")) {
          EXPECT_TRUE(fs::exists(e.path() / "metrics.json")) << e.path();
        }
      }
    }
    const CliResult resumed = run_bcisim(shell_words(args), dir);
    EXPECT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(slurp(out / "sweep.csv"), want_csv);
    EXPECT_EQ(slurp(out / "sweep.json"), slurp(dir / "reference" / "sweep.json"));
    for (const auto& e : fs::directory_iterator(out / "points")) EXPECT_FALSE(e.path().string().ends_with(".partial")) << e.path();
  }
  EXPECT_GE(spread.interrupted(), kKillPoints / 2) << "most of the " << spread.tried() << " kills came after the sweep had ended";
  std::printf("sweep: %d kill points, %d interrupted it\n", spread.tried(), spread.interrupted());
}

TEST(Interrupts, ASigintStopsSynthAndASigtermStopsEvaluateEachWithItsExitCodeAndMessage) {
  for (const auto& [command, scenario, signo] :
       std::vector<std::tuple<std::string, std::string, int>>{{"synth", "/scenarios/rakshit2020_calibration.yaml", SIGINT},
                                                              {"evaluate", "/scenarios/regression/ha2021_offline.yaml", SIGTERM}}) {
    SCOPED_TRACE(command);
    const fs::path dir = scratch("signal_" + command);
    const fs::path out = dir / "out";
    ::setenv("BCISIM_CACHE_DIR", (dir / "cache").c_str(), 1);
    const pid_t pid = start_in_group({command, kSource + scenario, "--out", out.string()}, dir);
    // The signal once the staging directory exists: the command is under way.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!fs::exists(dir / "out.partial") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(fs::exists(dir / "out.partial")) << "the command never started writing";
    ASSERT_EQ(::kill(pid, signo), 0);
    EXPECT_EQ(wait_for(pid), 128 + signo);
    const std::string err = slurp(dir / "stderr");
    EXPECT_NE(err.find(std::string("interrupted by ") + (signo == SIGINT ? "SIGINT" : "SIGTERM")), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir / "out.partial"));
    ::unsetenv("BCISIM_CACHE_DIR");
  }
}
