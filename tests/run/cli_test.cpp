// The bcisim executable end to end: whole runs are byte-identical, every bad input exits 2 with
// file:line:col and leaves no output directory behind.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result run_cli(const std::string& args) {
  const std::string cmd = std::string(BCISIM_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Scratch {
 public:
  explicit Scratch(const std::string& name)
      : dir_(fs::path(BCISIM_BINARY_DIR) / "test-scratch" / "cli" / name) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const std::string kScenario = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_plant.yaml";

}  // namespace

TEST(Cli, SameScenarioTwiceGivesIdenticalBytes) {
  Scratch s("determinism");
  const Result a = run_cli("run " + kScenario + " --out " + (s.dir() / "a").string());
  const Result b = run_cli("run " + kScenario + " --out " + (s.dir() / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* f : {"metrics.json", "events.jsonl", "trials.csv", "scenario.resolved.yaml", "root_locus.csv"}) {
    const std::string x = slurp(s.dir() / "a" / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, slurp(s.dir() / "b" / f)) << f << " differs between two runs";
  }
}

// The closed loop through the executable (issue 5): the same scenario and seed twice give
// byte-identical metrics.json, trials.csv, events.jsonl and trace.csv; its resolved scenario
// reruns to the same metrics. Small: two trials of one subject, oracle decoders, the ODE Jaco.
TEST(Cli, ClosedLoopTwiceGivesIdenticalBytes) {
  Scratch s("closed_loop");
  const std::string loop = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed_oracle.yaml" +
                           " --set subjects.count=1 --set task.trials=2 --set trace.enabled=true";
  const Result a = run_cli("run " + loop + " --out " + (s.dir() / "a").string());
  const Result b = run_cli("run " + loop + " --out " + (s.dir() / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(a.output.find("Table IX"), std::string::npos) << a.output;
  for (const char* f : {"metrics.json", "events.jsonl", "trials.csv", "trace.csv", "scenario.resolved.yaml"}) {
    const std::string x = slurp(s.dir() / "a" / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, slurp(s.dir() / "b" / f)) << f << " differs between two runs";
  }
  const Result again = run_cli("run " + (s.dir() / "a" / "scenario.resolved.yaml").string() + " --out " + (s.dir() / "c").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(slurp(s.dir() / "a" / "metrics.json"), slurp(s.dir() / "c" / "metrics.json"));
}

// -j/--jobs (threads for independent subjects) never reaches the output: Ha 2021's offline
// evaluation of three subjects on one and on three threads gives the same bytes; a bad count is
// bad input.
TEST(Cli, EvaluateGivesTheSameBytesForAnyJobs) {
  Scratch s("jobs");
  const std::string offline = std::string(BCISIM_SOURCE_DIR) + "/scenarios/ha2021_offline.yaml --set subjects.count=3";
  const Result one = run_cli("evaluate " + offline + " -j 1 --out " + (s.dir() / "one").string());
  const Result three = run_cli("evaluate " + offline + " --jobs 3 --out " + (s.dir() / "three").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  ASSERT_EQ(three.exit_code, 0) << three.output;
  for (const char* f : {"metrics.json", "trials.csv", "events.jsonl"}) {  // (this experiment logs no events)
    const std::string x = slurp(s.dir() / "one" / f);
    EXPECT_EQ(x, slurp(s.dir() / "three" / f)) << f << " differs between -j 1 and -j 3";
  }
  EXPECT_NE(slurp(s.dir() / "one" / "trials.csv").find("\n2,"), std::string::npos);  // the third subject is in it
  EXPECT_EQ(run_cli("evaluate " + offline + " -j -1 --out " + (s.dir() / "bad").string()).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(s.dir() / "bad"));
}

// A URDF that does not load is bad input of the closed loop: exit 2, one message naming the
// file and the `arm` key, and no output directory.
TEST(Cli, ClosedLoopWithABrokenUrdfIsBadInput) {
  Scratch s("bad_urdf");
  const fs::path urdf = s.write("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot>\n");
  const fs::path out = s.dir() / "o";
  const Result r = run_cli("run " + std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed_oracle.yaml --set subjects.count=1" +
                           " --set task.trials=1 --set arm.urdf=" + urdf.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("broken.urdf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": arm: "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(fs::path(out.string() + ".partial")));
}

TEST(Cli, ResolvedScenarioReproducesTheRun) {
  Scratch s("resolved");
  ASSERT_EQ(run_cli("run " + kScenario + " --set analysis.lambda=1 --out " + (s.dir() / "a").string()).exit_code, 0);
  const Result again = run_cli("run " + (s.dir() / "a" / "scenario.resolved.yaml").string() + " --out " + (s.dir() / "b").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(slurp(s.dir() / "a" / "metrics.json"), slurp(s.dir() / "b" / "metrics.json"));
  EXPECT_NE(slurp(s.dir() / "a" / "metrics.json").find("\"lambda_per_s\": 1.0"), std::string::npos);
}

TEST(Cli, RunPrintsTheMarginAndTheMotorMetrics) {
  Scratch s("print");
  const Result r = run_cli("run " + kScenario + " --out " + (s.dir() / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 < K < 4.1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("16.129"), std::string::npos) << r.output;
}

TEST(Cli, AnalyzeRootLocusReportsTheMargin) {
  Scratch s("analyze");
  const fs::path csv = s.dir() / "locus.csv";
  const Result r = run_cli("analyze root-locus --lambda 0.5 --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("0 < K < ([0-9.]+)"))) << r.output;
  EXPECT_NEAR(std::stod(m[1]), 4.11, 0.01);
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_TRUE(fs::exists(s.dir() / "locus.features.json"));
  const Result rounded = run_cli("analyze root-locus --coefficients rounded_eq20");
  ASSERT_TRUE(std::regex_search(rounded.output, m, std::regex("0 < K < ([0-9.]+)"))) << rounded.output;
  EXPECT_NEAR(std::stod(m[1]), 4.16, 0.01);
  EXPECT_EQ(run_cli("analyze root-locus --lambda -1").exit_code, 2);
}

TEST(Cli, AnalyzeStepPrintsMetrics) {
  const Result r = run_cli("analyze step --K 1 --lambda 0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("peak overshoot"), std::string::npos);
  EXPECT_NE(r.output.find("2 % settling time"), std::string::npos);
  EXPECT_NE(run_cli("analyze step --K 5 --lambda 0.5").output.find("UNSTABLE"), std::string::npos);
}

// Every kind of bad input: exit code 2, one message naming file:line:col, no output directory.
struct BadInput {
  const char* name;
  const char* yaml;       // scenario file text (nullptr: use the shipped scenario)
  const char* extra_args;
  const char* location;   // regex the message must contain
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsTwoWithLocationAndWritesNothing) {
  const BadInput& c = GetParam();
  Scratch s(std::string("bad_") + c.name);
  const std::string file = c.yaml ? s.write("scenario.yaml", c.yaml).string() : kScenario;
  const fs::path out = s.dir() / "out";
  const Result r = run_cli("run " + file + " --out " + out.string() + " " + c.extra_args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(c.location))) << "message: " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one message: " << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(fs::path(out.string() + ".partial")));
  // validate agrees
  EXPECT_EQ(run_cli("validate " + file + " " + c.extra_args).exit_code, 2);
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, CliBadInput,
    ::testing::Values(
        BadInput{"unknown_key", "name: t\nexperiment: rakshit2020/plant_step\nplant:\n  motr: {}\n", "", "scenario.yaml:4:3: .*motr.*did you mean 'motor'"},
        BadInput{"wrong_type", "name: t\nexperiment: rakshit2020/plant_step\nplant:\n  communication_step: fast\n", "", "scenario.yaml:4:23: plant.communication_step"},
        BadInput{"out_of_range", "name: t\nexperiment: rakshit2020/plant_step\nplant:\n  motor:\n    armature_resistance: -1.2\n", "",
                 "scenario.yaml:5:26: plant.motor.armature_resistance: expected"},
        BadInput{"missing_required", "name: t\n", "", "scenario.yaml:1:1: .*experiment"},
        BadInput{"missing_file", "extends: nowhere.yaml\nname: t\nexperiment: rakshit2020/plant_step\n", "", "scenario.yaml:1:10: .*nowhere.yaml"},
        BadInput{"duplicate_key", "name: t\nexperiment: rakshit2020/plant_step\nname: u\n", "", "scenario.yaml:3:1: .*name.*line 1"},
        BadInput{"malformed_yaml", "name: t\nexperiment: [plant_step\n", "", "scenario.yaml:[0-9]+:[0-9]+: "},
        BadInput{"bad_set_unknown", nullptr, "--set analysis.lamda=1", "--set\\[1\\]:1:10: .*lamda.*did you mean 'lambda'"},
        BadInput{"bad_set_type", nullptr, "--set analysis.lambda=abc", "--set\\[1\\]:1:17: analysis.lambda"},
        BadInput{"bad_set_syntax", nullptr, "--set analysis.lambda", "--set\\[1\\]:1:[0-9]+: "}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, UnknownSubcommandOrOptionExitsTwo) {
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
  EXPECT_EQ(run_cli("run").exit_code, 2);
  EXPECT_EQ(run_cli("run " + kScenario + " --bogus").exit_code, 2);
}

TEST(Cli, MissingScenarioFileExitsTwo) {
  const Result r = run_cli("run /nonexistent/x.yaml --out /tmp/never");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/x.yaml"), std::string::npos);
}

namespace {
const std::string kCalibration = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_calibration.yaml";
const std::string kSmallSynth = " --set subjects.count=2 --set calibration.repetitions=3";
}  // namespace

TEST(CliSynth, SameScenarioTwiceGivesIdenticalRecordingsAndLog) {
  Scratch s("synth_determinism");
  const Result a = run_cli("synth " + kCalibration + kSmallSynth + " --out " + (s.dir() / "a").string());
  const Result b = run_cli("synth " + kCalibration + kSmallSynth + " --out " + (s.dir() / "b").string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* f : {"metrics.json", "events.jsonl", "trials.csv", "s00/eeg.edf", "s01/eeg.edf"}) {
    const std::string x = slurp(s.dir() / "a" / f);
    EXPECT_GT(x.size(), 50u) << f;
    EXPECT_EQ(x, slurp(s.dir() / "b" / f)) << f << " differs between two runs";
  }
  EXPECT_NE(slurp(s.dir() / "a" / "s00/eeg.edf"), slurp(s.dir() / "a" / "s01/eeg.edf"));
}

TEST(CliSynth, RefusesAnotherExperimentAsBadInput) {
  Scratch s("synth_wrong");
  const Result r = run_cli("synth " + kScenario + " --out " + (s.dir() / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("experiment"), std::string::npos);
  EXPECT_FALSE(fs::exists(s.dir() / "o"));
}

TEST(CliSynth, SubjectsPrintsEveryProfileParameterPerSubject) {
  const Result r = run_cli("subjects " + kCalibration + " --set subjects.count=3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("p300_latency_s"), std::string::npos);
  EXPECT_NE(r.output.find("erd_mu_depth"), std::string::npos);
  EXPECT_NE(r.output.find("s2"), std::string::npos);
  EXPECT_EQ(run_cli("subjects " + kCalibration + " --set subjects.count=0").exit_code, 2);
}

TEST(CliEvaluate, WritesTheDecoderMetricsAndRefusesOtherExperiments) {
  Scratch s("evaluate");
  const std::string file = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_decoders.yaml";
  const Result r = run_cli("evaluate " + file +
                           " --set subjects.count=1 --set calibration.repetitions=7 --set evaluation.k_folds=0"
                           " --set evaluation.compare_classifiers=false --set evaluation.compare_csp=false"
                           " --set evaluation.decoders=[p300] --out " + (s.dir() / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Table V"), std::string::npos) << r.output;
  const std::string metrics = slurp(s.dir() / "o" / "metrics.json");
  for (const char* key : {"\"p300\"", "\"ca\"", "\"tpr\"", "\"fpr\"", "\"kappa\"", "\"time_s\"", "\"per_subject\""}) {
    EXPECT_NE(metrics.find(key), std::string::npos) << key;
  }
  EXPECT_EQ(run_cli("evaluate " + kCalibration + " --out " + (s.dir() / "x").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(s.dir() / "x"));
}

TEST(CliEvaluate, SubjectsThatCannotBeEvaluatedAreResultsNotAFailedRun) {
  // Recorded on the MI decoder's six electrodes only, the common average reference leaves them
  // rank-deficient and no subject's CSP trains (issue 17): evaluate still completes (exit 0),
  // writes its files, and says which subjects failed and why, on stdout and in metrics.json.
  Scratch s("evaluate_failed_subjects");
  const std::string file = std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_decoders.yaml";
  const Result r = run_cli("evaluate " + file +
                           " --set subjects.count=2 --set calibration.repetitions=7 --set evaluation.k_folds=0"
                           " --set evaluation.compare_classifiers=false --set evaluation.compare_csp=false --set evaluation.compare_reference=false"
                           " --set evaluation.decoders=[mi] --set 'eeg.channels=[C3, C4, Cz, P3, P4, Pz]' --out " + (s.dir() / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("  failed: subject 0: mi decoder: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  failed: subject 1: mi decoder: "), std::string::npos) << r.output;
  const std::string metrics = slurp(s.dir() / "o" / "metrics.json");
  EXPECT_NE(metrics.find("\"subjects_failed\""), std::string::npos) << metrics;
  EXPECT_TRUE(fs::exists(s.dir() / "o" / "events.jsonl"));
  EXPECT_FALSE(fs::exists(s.dir() / "o.partial"));
}
