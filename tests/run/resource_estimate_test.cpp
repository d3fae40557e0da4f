// Resource limits (issue 17 part 6): a scenario whose files or memory would exceed what the
// machine has is refused before anything is written, with the estimate, the limit and the keys
// that drive it, located in the scenario file; an ordinary scenario runs. The estimate is checked
// against what small runs of each kind really write (and, for memory, against a child run's
// peak resident memory), so that a change of the outputs that makes its figures stale shows here.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/run/bhattacharyya/experiments.hpp"
#include "engine/run/ha2021/experiments.hpp"
#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/resource_estimate.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/run/cli_process.hpp"

using namespace bcisim;
namespace fs = std::filesystem;

namespace {

const std::string kScenarios = std::string(BCISIM_SOURCE_DIR) + "/scenarios/";
// The 28 electrodes the montage knows (scenario::kChannelChoices): the most a scenario can record.
const std::string kAllChannels =
    "eeg.channels=[Fp1, Fp2, FPz, Fz, F3, F4, F7, F8, FCz, FC3, FC4, C3, C4, Cz, T7, T8, CPz, CP3, CP4, P3, P4, Pz, P7, P8, POz, O1, O2, Oz]";
// The issue's example at the scenario's bounds (subjects.count <= 10000, 28 electrodes): every
// subject's 60-repetition calibration (2042 s) at 512 Hz, written as EDF.
const std::vector<std::string> kHugeSynth{"subjects.count=10000", kAllChannels, "eeg.sampling_rate=512"};

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "resource_limits" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

run::ResourceLimits limits(double disk, double memory) {
  return {.disk = {.bytes = disk, .description = "free under /data", .basis = "", .overridden = false},
          .memory = {.bytes = memory, .description = "of memory available", .basis = "MemAvailable in /proc/meminfo", .overridden = false}};
}

// The message check_resources throws, or "" when it accepts.
std::string refusal(const scenario::Scenario& sc, const run::ResourceLimits& l, const run::KeyLocator& locate = {}, std::size_t threads = 2) {
  try {
    run::check_resources(sc, run::estimate_resources(sc, threads), l, locate);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

double bytes_under(const fs::path& dir) {
  double total = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) total += static_cast<double>(e.file_size());
  return total;
}

const run::ExperimentRegistry& registry() {
  static const run::ExperimentRegistry r = [] {
    run::ExperimentRegistry x;
    run::add_rakshit2020_experiments(x);
    run::add_ha2021_experiments(x);
    run::add_bhattacharyya_experiments(x);
    return x;
  }();
  return r;
}

// Scoped environment variable.
struct Env {
  Env(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
  ~Env() { ::unsetenv(name_); }
  const char* name_;
};

// Runs bcisim on a scenario that must be refused, killed after `seconds` if it is not: a refusal
// takes milliseconds, and a run that were not refused would write hundreds of GB.
cli_test::CliResult run_refused(const std::vector<std::string>& args, const fs::path& scratch, int seconds = 30) {
  const fs::path out_file = scratch / "stdout", err_file = scratch / "stderr";
  const pid_t pid = cli_test::start_bcisim(args, out_file, err_file);
  cli_test::CliResult r;
  int status = 0;
  for (int waited_ms = 0; ::waitpid(pid, &status, WNOHANG) == 0; waited_ms += 20) {
    if (waited_ms > seconds * 1000) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ADD_FAILURE() << "bcisim was not refused within " << seconds << " s: killed";
      break;
    }
    ::usleep(20000);
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = cli_test::slurp(out_file);
  r.err = cli_test::slurp(err_file);
  return r;
}

}  // namespace

TEST(ResourceEstimate, TheEdfRecordingsAreCountedByteForByte) {
  // 10000 x (header 256 x (28 + 2) + 2042 records of 28 x 512 int16 samples and a 160-byte
  // annotation slot), and one recording's samples again while it is closed.
  const auto sc = scenario::load_scenario(kScenarios + "rakshit2020_calibration.yaml", kHugeSynth);
  const auto estimate = run::estimate_resources(sc, 2);
  const run::ResourceTerm* edf = estimate.largest(run::Resource::kDisk);
  ASSERT_NE(edf, nullptr);
  EXPECT_EQ(edf->what, "EDF recordings: 10000 x 28 channels x 512 Hz x 2042 s x 2 bytes");
  const double samples = 2042.0 * 28 * 512 * 2;
  EXPECT_DOUBLE_EQ(edf->bytes, 10000 * (256.0 * 30 + samples + 2042.0 * 160));
  bool closing = false;
  for (const run::ResourceTerm& t : estimate.terms) {
    if (t.what != "the samples of the recording being closed (<edf>.samples.part)") continue;
    closing = true;
    EXPECT_DOUBLE_EQ(t.bytes, samples);
  }
  EXPECT_TRUE(closing);
  EXPECT_EQ(edf->keys, (std::vector<std::string>{"subjects.count", "eeg.channels", "eeg.sampling_rate", "calibration.repetitions"}));
  EXPECT_EQ(run::format_bytes(estimate.total(run::Resource::kDisk)), "590.3 GB");
  // eeg.edf: false writes no recording.
  const auto no_edf = scenario::load_scenario(kScenarios + "rakshit2020_calibration.yaml", {"subjects.count=10000", "eeg.edf=false"});
  for (const run::ResourceTerm& t : run::estimate_resources(no_edf, 2).terms) EXPECT_EQ(t.what.find("EDF"), std::string::npos) << t.what;
}

TEST(ResourceEstimate, TheIssuesExampleIsRefusedAtItsKeyWithTheEstimateAndTheLimit) {
  // The scenario file sets the count; the error points at it.
  const fs::path dir = fresh_dir("located");
  const fs::path file = dir / "huge_calibration.yaml";
  std::ofstream(file) << "extends: " << kScenarios << "rakshit2020_calibration.yaml\n"
                      << "subjects:\n"
                      << "  count: 10000\n"
                      << "eeg:\n"
                      << "  sampling_rate: 512\n";
  const std::vector<std::string> sets{kAllChannels};
  const auto sc = scenario::load_scenario(file, sets);
  const std::string message = refusal(sc, limits(100e9, 16e9), run::locate_keys_in(file, sets));
  EXPECT_EQ(message, file.string() + ":3:10: subjects.count: expected a run whose files fit in the 100.0 GB free under /data "
                                     "(BCISIM_DISK_LIMIT_BYTES sets another limit), got an estimated 590.3 GB of files (EDF recordings: "
                                     "10000 x 28 channels x 512 Hz x 2042 s x 2 bytes = 588.8 GB; events.jsonl, trials.csv, metrics.json "
                                     "at their measured bytes per second of recording = 1.4 GB; driven by subjects.count, eeg.channels, "
                                     "eeg.sampling_rate, calibration.repetitions); nothing was written");
  // Set on the command line instead: located at the --set option's value.
  const auto by_set = scenario::load_scenario(kScenarios + "rakshit2020_calibration.yaml", kHugeSynth);
  const std::string set_message = refusal(by_set, limits(100e9, 16e9), run::locate_keys_in(kScenarios + "rakshit2020_calibration.yaml", kHugeSynth));
  EXPECT_EQ(set_message.rfind("--set[1]:1:16: subjects.count: expected a run whose files fit in the 100.0 GB free under /data", 0), 0u) << set_message;
  // Without a locator (the library called on a Scenario alone): at the scenario's name.
  EXPECT_EQ(refusal(by_set, limits(100e9, 16e9)).rfind("scenario 'rakshit2020_calibration': subjects.count: expected", 0), 0u);
}

TEST(ResourceEstimate, MemoryIsRefusedWithTheRecordingsHeldAndTheThreads) {
  // The decoder evaluation holds each subject's session (and its filtered copies and epochs)
  // in memory, one per thread: at 4096 Hz on 28 electrodes, 2042 s is 1.9 GB a copy.
  const auto sc = scenario::load_scenario(kScenarios + "rakshit2020_decoders.yaml", {kAllChannels, "eeg.sampling_rate=4096"});
  const auto one = run::estimate_resources(sc, 1).total(run::Resource::kMemory);
  const auto four = run::estimate_resources(sc, 4).total(run::Resource::kMemory);
  EXPECT_NEAR(four / one, 4.0, 0.01);  // -j 4: four subjects in flight
  const std::string message = refusal(sc, limits(1e12, 16e9), {}, 4);
  EXPECT_NE(message.find("eeg.sampling_rate: expected a run that fits in the 16.0 GB of memory available (MemAvailable in /proc/meminfo; "
                         "BCISIM_MEMORY_LIMIT_BYTES sets another limit), got an estimated 45.0 GB of memory (recordings held to calibrate or "
                         "evaluate on: 4 at once (-j) x 28 channels x 4096 Hz x 2042 s x 8 bytes x 6"),
            std::string::npos)
      << message;
  EXPECT_EQ(refusal(sc, limits(1e12, 64e9), {}, 4), "");
}

TEST(ResourceEstimate, BothResourcesOverGiveOneLineEach) {
  const auto sc = scenario::load_scenario(kScenarios + "rakshit2020_calibration.yaml", kHugeSynth);
  const std::string message = refusal(sc, limits(1e9, 1e3));
  ASSERT_NE(message.find('\n'), std::string::npos) << message;
  EXPECT_NE(message.find("subjects.count: expected a run whose files fit in the 1.0 GB"), std::string::npos) << message;
  EXPECT_NE(message.find("\nscenario 'rakshit2020_calibration': subjects.count: expected a run that fits in the 1.0 kB of memory"), std::string::npos)
      << message;
}

TEST(ResourceEstimate, EveryShippedScenarioFitsAModestMachine) {
  // 10 GB of disk, 2 GB of memory, two threads: the shipped runs are far below (the largest:
  // the calibration's ten EDF recordings, 86 MB; the ErrP decoder evaluation, 0.4 GB of memory).
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (e.path().extension() != ".yaml") continue;
    const auto sc = scenario::load_scenario(e.path());
    EXPECT_EQ(refusal(sc, limits(10e9, 2e9)), "") << e.path();
  }
}

TEST(ResourceEstimate, TheLimitsAreTheMachinesUnlessTheEnvironmentSetsThem) {
  ::unsetenv("BCISIM_DISK_LIMIT_BYTES");
  ::unsetenv("BCISIM_MEMORY_LIMIT_BYTES");
  const fs::path dir = fresh_dir("limits");
  const run::ResourceLimits machine = run::resource_limits(dir / "not" / "yet");  // the nearest existing folder's file system
  EXPECT_GT(machine.disk.bytes, 0);
  EXPECT_EQ(machine.disk.description, "free under " + dir.string());
  EXPECT_FALSE(machine.disk.overridden);
  EXPECT_GT(machine.memory.bytes, 0);
  EXPECT_EQ(machine.memory.basis, "MemAvailable in /proc/meminfo");
  {
    const Env disk("BCISIM_DISK_LIMIT_BYTES", "123456");
    const Env memory("BCISIM_MEMORY_LIMIT_BYTES", "7890");
    const run::ResourceLimits set = run::resource_limits(dir);
    EXPECT_EQ(set.disk.bytes, 123456);
    EXPECT_EQ(set.disk.description, "set by BCISIM_DISK_LIMIT_BYTES");
    EXPECT_TRUE(set.disk.overridden);
    EXPECT_EQ(set.memory.bytes, 7890);
  }
  const Env bad("BCISIM_MEMORY_LIMIT_BYTES", "12G");
  try {
    (void)run::resource_limits(dir);
    ADD_FAILURE() << "accepted BCISIM_MEMORY_LIMIT_BYTES=12G";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_STREQ(e.what(), "environment: BCISIM_MEMORY_LIMIT_BYTES: expected a whole number of bytes, got '12G'");
  }
}

TEST(ResourceEstimate, TheEstimateFollowsWhatSmallRunsWrite) {
  // Each kind of estimate against the bytes a small run writes: the EDF recordings to 2 %, the
  // text outputs (measured figures) to within a factor 1.6.
  struct Case {
    const char* file;
    std::vector<std::string> sets;
    double low, high;  // bounds on estimate / written
  };
  const std::vector<Case> cases{
      {"rakshit2020_calibration.yaml", {"subjects.count=2", "calibration.repetitions=4"}, 0.98, 1.02},
      {"ha2021_synth.yaml", {"subjects.count=2", "protocol.trials=2"}, 0.98, 1.02},
      {"bhattacharyya_synth.yaml", {"subjects.count=2", "protocol.trials_per_session=12", "protocol.sessions=2"}, 0.98, 1.02},
      {"rakshit2020_proposed_oracle.yaml", {"subjects.count=2", "task.trials=5"}, 0.7, 1.6},
      {"rakshit2020_proposed_oracle.yaml", {"subjects.count=2", "task.trials=5", "trace.enabled=true"}, 0.7, 1.6},
      {"ha2021_meal_oracle.yaml", {"subjects.count=1", "meal.meals=1"}, 0.7, 1.6},
      {"bhattacharyya_online_oracle.yaml", {"subjects.count=1", "online.runs_per_subject=6"}, 0.7, 1.6},
  };
  const fs::path dir = fresh_dir("follow");
  for (const Case& c : cases) {
    const auto sc = scenario::load_scenario(kScenarios + c.file, c.sets);
    const fs::path out = dir / "run";
    run::run_to_directory(registry(), sc, out);
    // Not on disk at the end: the temporary copy of the recording being closed.
    double estimate = 0;
    for (const run::ResourceTerm& t : run::estimate_resources(sc, 2).terms)
      if (t.resource == run::Resource::kDisk && t.what.find("being closed") == std::string::npos) estimate += t.bytes;
    const double written = bytes_under(out);
    EXPECT_GE(estimate / written, c.low) << c.file << " estimate " << estimate << " written " << written;
    EXPECT_LE(estimate / written, c.high) << c.file << " estimate " << estimate << " written " << written;
    fs::remove_all(out);
  }
}

TEST(ResourceEstimate, TheMemoryEstimateFollowsAChildRunsPeakResidentMemory) {
  // ha2021/offline holds each subject's 713 s session (7 electrodes at 512 Hz: 20 MB) and a
  // preprocessed copy per detector; the child's peak resident memory (the program itself is
  // ~17 MB more) must be matched by the estimate to within [0.6, 1.1].
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine inflate the resident memory";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
  GTEST_SKIP() << "the sanitizer's shadow memory inflates the resident memory";
#endif
#endif
  const fs::path dir = fresh_dir("memory");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr || std::freopen("/dev/null", "w", stderr) == nullptr) ::_exit(126);
    const std::string out = (dir / "run").string();
    std::string exe = BCISIM_CLI;
    const std::string file = kScenarios + "ha2021_offline.yaml";
    std::vector<std::string> args{exe, "run", file, "--set", "subjects.count=1", "--jobs", "1", "--out", out};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  const double peak = static_cast<double>(usage.ru_maxrss) * 1024;  // Linux: kilobytes
  const auto sc = scenario::load_scenario(kScenarios + "ha2021_offline.yaml", {"subjects.count=1"});
  const double estimate = run::estimate_resources(sc, 1).total(run::Resource::kMemory);
  EXPECT_GE(estimate / peak, 0.6) << "estimate " << estimate << " peak " << peak;
  EXPECT_LE(estimate / peak, 1.1) << "estimate " << estimate << " peak " << peak;
  fs::remove_all(dir);
}

// ---- The bcisim executable ------------------------------------------------------------------

TEST(ResourceLimitsCli, TheIssuesExampleExitsTwoAndWritesNothing) {
  const fs::path dir = fresh_dir("cli_refused");
  const fs::path out = dir / "huge";
  const Env disk("BCISIM_DISK_LIMIT_BYTES", "100000000000");  // 100 GB, whatever this machine has
  std::vector<std::string> args{"synth", kScenarios + "rakshit2020_calibration.yaml", "--out", out.string()};
  for (const std::string& s : kHugeSynth) args.insert(args.end(), {"--set", s});
  const cli_test::CliResult r = run_refused(args, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("subjects.count: expected a run whose files fit in the 100.0 GB set by BCISIM_DISK_LIMIT_BYTES, got an estimated "
                       "590.3 GB of files (EDF recordings: 10000 x 28 channels x 512 Hz x 2042 s x 2 bytes = 588.8 GB;"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("nothing was written\n"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(run::staging_dir_of(out)));
}

TEST(ResourceLimitsCli, WithTheMachinesOwnLimitsTooMuchIsRefusedAndAnOrdinaryRunRuns) {
  ::unsetenv("BCISIM_DISK_LIMIT_BYTES");
  ::unsetenv("BCISIM_MEMORY_LIMIT_BYTES");
  const fs::path dir = fresh_dir("cli_machine");
  // 10000 subjects x 28 electrodes x 4096 Hz x 10000 repetitions (3.9 days each): 780 PB.
  const fs::path huge = dir / "huge";
  const cli_test::CliResult refused =
      run_refused({"synth", kScenarios + "rakshit2020_calibration.yaml", "--set", "subjects.count=10000", "--set", kAllChannels, "--set",
                   "eeg.sampling_rate=4096", "--set", "calibration.repetitions=10000", "--out", huge.string()},
                  dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("subjects.count: expected a run whose files fit in the "), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find(" free under " + dir.string() + " (BCISIM_DISK_LIMIT_BYTES sets another limit), got an estimated "), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(huge));
  // The shipped calibration at two subjects and four repetitions: written as always.
  const fs::path small = dir / "small";
  const cli_test::CliResult ran = cli_test::run_bcisim(
      "synth " + kScenarios + "rakshit2020_calibration.yaml --set subjects.count=2 --set calibration.repetitions=4 --out " + small.string(), dir);
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_TRUE(fs::exists(small / "metrics.json"));
  EXPECT_TRUE(fs::exists(small / "s01" / "eeg.edf"));
}

TEST(ResourceLimitsCli, TheEnvironmentLowersOrRaisesTheLimits) {
  const fs::path dir = fresh_dir("cli_env");
  const fs::path out = dir / "run";
  const std::string small = "synth " + kScenarios + "rakshit2020_calibration.yaml --set subjects.count=2 --set calibration.repetitions=4 --out " + out.string();
  {
    const Env disk("BCISIM_DISK_LIMIT_BYTES", "1000000");  // 1 MB: the two recordings are 1.0 MB, with the text 1.6 MB
    const cli_test::CliResult r = cli_test::run_bcisim(small, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("expected a run whose files fit in the 1.0 MB set by BCISIM_DISK_LIMIT_BYTES, got an estimated 1.6 MB of files"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    const Env memory("BCISIM_MEMORY_LIMIT_BYTES", "1000000");
    const cli_test::CliResult r = cli_test::run_bcisim("run " + kScenarios + "rakshit2020_decoders.yaml --out " + out.string(), dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("eeg.sampling_rate: expected a run that fits in the 1.0 MB set by BCISIM_MEMORY_LIMIT_BYTES, got an estimated"), std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  {
    // Raised above the estimate, the same run is written.
    const Env disk("BCISIM_DISK_LIMIT_BYTES", "2000000");
    const cli_test::CliResult r = cli_test::run_bcisim(small, dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "metrics.json"));
  }
  fs::remove_all(out);
  {
    const Env bad("BCISIM_DISK_LIMIT_BYTES", "lots");
    const cli_test::CliResult r = cli_test::run_bcisim(small, dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "environment: BCISIM_DISK_LIMIT_BYTES: expected a whole number of bytes, got 'lots'\n");
  }
}
