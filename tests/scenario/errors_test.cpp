// Every kind of bad input gives one line "file:line:col: key.path: ..." (DESIGN.md, "Programs and
// files"); each test checks the whole message, so the location is pinned down exactly.

#include <gtest/gtest.h>

#include "engine/scenario/scenario.hpp"
#include "tests/scenario/test_support.hpp"

namespace bcisim::scenario {
namespace {

using testing::error_of;
using testing::kMinimal;
using testing::ScratchDir;

class ErrorsTest : public ::testing::Test {
 protected:
  ErrorsTest() : file_((scratch_.path() / "s.yaml").generic_string()) {}
  // Writes `text` as the scenario file and loads it; returns the error message.
  std::string load_error(std::string_view text) {
    scratch_.write("s.yaml", text);
    return error_of([&] { load_scenario(file_); });
  }
  const std::string& file() const { return file_; }

 private:
  ScratchDir scratch_;
  std::string file_;
};

TEST_F(ErrorsTest, ValidMinimalFileLoads) {
  EXPECT_EQ(load_error(kMinimal), "no error");
}

TEST_F(ErrorsTest, UnknownKeySuggestsTheClosestAllowedKey) {
  const std::string message = load_error(
      "name: t\n"
      "experiment: rakshit2020/plant_step\n"
      "plant:\n"
      "  motr:\n"
      "    torque_constant: 1\n");
  EXPECT_EQ(message, file() + ":4:3: plant.motr: unknown key 'motr' (did you mean 'motor'?)");
}

TEST_F(ErrorsTest, UnknownKeyFarFromEveryKeyListsTheAllowedKeys) {
  const std::string message = load_error(std::string(kMinimal) + "zzzzqqq: 1\n");
  EXPECT_EQ(message, file() +
                         ":3:1: zzzzqqq: unknown key 'zzzzqqq'; allowed here: name, description, "
                         "seed, experiment, plant, step_response, eeg, subjects, arm, analysis, calibration, decoders, "
                         "evaluation, task, person, controller, online, trace, sweep");
}

TEST_F(ErrorsTest, MisspeltRequiredKeyIsReportedAsUnknownNotMissing) {
  const std::string message = load_error("name: t\nexperment: plant_step\n");
  EXPECT_EQ(message,
            file() + ":2:1: experment: unknown key 'experment' (did you mean 'experiment'?)");
}

TEST_F(ErrorsTest, StringWhereANumberIsExpected) {
  const std::string message = load_error(std::string(kMinimal) +
                                         "plant:\n"
                                         "  motor:\n"
                                         "    armature_resistance: fast\n");
  EXPECT_EQ(message, file() +
                         ":5:26: plant.motor.armature_resistance: expected a number > 0 (ohm), "
                         "got fast");
}

TEST_F(ErrorsTest, QuotedNumberIsAStringNotANumber) {
  const std::string message = load_error(std::string(kMinimal) + "analysis:\n  lambda: \"0.5\"\n");
  EXPECT_EQ(message,
            file() + ":4:11: analysis.lambda: expected a number > 0 (1/s), got \"0.5\"");
}

TEST_F(ErrorsTest, MappingWhereAScalarIsExpected) {
  const std::string message = load_error(std::string(kMinimal) + "seed: {a: 1}\n");
  EXPECT_EQ(message, file() + ":3:7: seed: expected an integer >= 0, got a mapping");
}

TEST_F(ErrorsTest, ListWhereAStringIsExpected) {
  const std::string message = load_error("name: [a, b]\nexperiment: rakshit2020/plant_step\n");
  EXPECT_EQ(message, file() + ":1:7: name: expected a string, got a list");
}

TEST_F(ErrorsTest, ScalarWhereASectionIsExpected) {
  const std::string message = load_error(std::string(kMinimal) + "plant: 3\n");
  EXPECT_EQ(message,
            file() + ":3:8: plant: expected a mapping (a section of keys), got 3");
}

TEST_F(ErrorsTest, EmptyValueIsReportedAtItsKey) {
  const std::string message = load_error(std::string(kMinimal) + "analysis:\n  lambda:\n");
  EXPECT_EQ(message,
            file() + ":4:3: analysis.lambda: expected a number > 0 (1/s), got nothing (null)");
}

TEST_F(ErrorsTest, NotABoolean) {
  const std::string message =
      load_error(std::string(kMinimal) + "step_response:\n  trace: yes\n");
  EXPECT_EQ(message, file() +
                         ":4:10: step_response.trace: expected a boolean (true or false), got yes");
}

TEST_F(ErrorsTest, NumberOutOfRange) {
  const std::string message = load_error(std::string(kMinimal) +
                                         "plant:\n"
                                         "  motor:\n"
                                         "    armature_resistance: -1.2\n");
  EXPECT_EQ(message, file() +
                         ":5:26: plant.motor.armature_resistance: expected a number > 0 (ohm), "
                         "got -1.2");
}

TEST_F(ErrorsTest, NumberOutsideAClosedInterval) {
  const std::string message = load_error(std::string(kMinimal) +
                                         "plant:\n"
                                         "  solver:\n"
                                         "    relative_tolerance: 0.1\n");
  EXPECT_EQ(message, file() +
                         ":5:25: plant.solver.relative_tolerance: expected a number in (0, 0.01], "
                         "got 0.1");
}

TEST_F(ErrorsTest, InfinityIsNotAcceptedAsANumber) {
  const std::string message =
      load_error(std::string(kMinimal) + "analysis:\n  step_duration: .inf\n");
  EXPECT_EQ(message, file() +
                         ":4:18: analysis.step_duration: expected a number in (0, 100000] (s), "
                         "got .inf");
}

TEST_F(ErrorsTest, IntegerOutOfRangeAndNotIntegral) {
  EXPECT_EQ(load_error(std::string(kMinimal) + "analysis:\n  root_locus:\n    points: 1\n"),
            file() + ":5:13: analysis.root_locus.points: expected an integer in [2, 1000000], "
                     "got 1");
  EXPECT_EQ(load_error(std::string(kMinimal) + "analysis:\n  root_locus:\n    points: 2.5\n"),
            file() + ":5:13: analysis.root_locus.points: expected an integer in [2, 1000000], "
                     "got 2.5");
}

TEST_F(ErrorsTest, NegativeSeed) {
  EXPECT_EQ(load_error(std::string(kMinimal) + "seed: -1\n"),
            file() + ":3:7: seed: expected an integer >= 0, got -1");
}

TEST_F(ErrorsTest, EnumValueNotInTheList) {
  const std::string message = load_error("name: t\nexperiment: closed_circuit\n");
  EXPECT_EQ(message, file() + ":2:13: experiment: expected one of rakshit2020/plant_step, rakshit2020/synth, rakshit2020/decoders, rakshit2020/closed_loop, ha2021/synth, ha2021/offline, ha2021/meal, bhattacharyya/synth, bhattacharyya/offline, bhattacharyya/planner, bhattacharyya/online, realism/benchmarks, got closed_circuit");
}

TEST_F(ErrorsTest, MissingRequiredKey) {
  EXPECT_EQ(load_error("experiment: rakshit2020/plant_step\n"),
            file() + ":1:1: name: missing required key 'name' (expected a string)");
  EXPECT_EQ(load_error("name: t\n"),
            file() + ":1:1: experiment: missing required key 'experiment' (expected one of "
                     "rakshit2020/plant_step, rakshit2020/synth, rakshit2020/decoders, rakshit2020/closed_loop, ha2021/synth, ha2021/offline, ha2021/meal, bhattacharyya/synth, bhattacharyya/offline, bhattacharyya/planner, bhattacharyya/online, realism/benchmarks)");
}

TEST_F(ErrorsTest, AnExperimentUnderItsNameFromBeforeTheSystemsSaysItsNewName) {
  // Issue 12 named the experiments by their system; an old file is told what to write.
  EXPECT_EQ(load_error("name: t\nexperiment: closed_loop\n"),
            file() + ":2:13: experiment: expected 'rakshit2020/closed_loop' (experiments are named "
                     "<system>/<experiment> since issue 12: write experiment: rakshit2020/closed_loop), got closed_loop");
  EXPECT_NE(load_error("name: t\nexperiment: synth\n").find("write experiment: rakshit2020/synth"), std::string::npos);
}

TEST_F(ErrorsTest, TheExperimentDecidesTheSectionsWhereverItIsWritten) {
  // The experiment is read before the keys are checked, so a system's section written above the
  // `experiment:` line is known; a section no system has is not.
  EXPECT_EQ(load_error("name: t\ncontroller:\n  lambda: 0.6\nexperiment: rakshit2020/closed_loop\n"), "no error");
  EXPECT_EQ(load_error("name: t\nmeal:\n  foods: 5\nexperiment: rakshit2020/closed_loop\n").substr(file().size()),
            ":2:1: meal: unknown key 'meal'; allowed here: name, description, seed, experiment, plant, step_response, eeg, "
            "subjects, arm, analysis, calibration, decoders, evaluation, task, person, controller, online, trace, sweep");
}

TEST_F(ErrorsTest, DuplicateKeyReportsTheSecondAndNamesTheFirst) {
  EXPECT_EQ(load_error("name: a\nexperiment: rakshit2020/plant_step\nname: b\n"),
            file() + ":3:1: name: duplicate key 'name' (first defined at line 1)");
  EXPECT_EQ(load_error(std::string(kMinimal) +
                       "plant:\n"
                       "  motor:\n"
                       "    torque_constant: 0.05\n"
                       "    rotor_inertia: 1e-3\n"
                       "    torque_constant: 0.07\n"),
            file() + ":7:5: plant.motor.torque_constant: duplicate key 'torque_constant' (first "
                     "defined at line 5)");
}

TEST_F(ErrorsTest, MalformedYamlUsesTheParserMark) {
  EXPECT_EQ(load_error("name: t\nexperiment: rakshit2020/plant_step\nplant: [1, 2\n"),
            file() + ":4:1: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(load_error("name: t\n  bad indent: 1\n"),
            file() + ":2:13: malformed YAML: illegal map value");
}

TEST_F(ErrorsTest, EmptyFile) {
  EXPECT_EQ(load_error(""),
            file() + ":1:1: expected a mapping of scenario keys at the top level, got an empty "
                     "document");
  EXPECT_EQ(load_error("# only a comment\n"),
            file() + ":1:1: expected a mapping of scenario keys at the top level, got an empty "
                     "document");
}

TEST_F(ErrorsTest, TopLevelNotAMapping) {
  EXPECT_EQ(load_error("- 1\n- 2\n"),
            file() + ":1:1: expected a mapping of scenario keys at the top level, got a list");
  EXPECT_EQ(load_error("just text\n"),
            file() + ":1:1: expected a mapping of scenario keys at the top level, got just text");
}

// Streams on which yaml-cpp 0.7's LoadAll never returns, adding null documents until memory runs
// out (jbeder/yaml-cpp#1319; the fuzzer's input was a shipped scenario with a stray "]"). The
// loader reads the first document and counts the rest with a bound: each ends in a located
// error, at once. A hang here is this test timing out.
TEST_F(ErrorsTest, StreamsThatHangYamlCppsLoadAllEndInALocatedError) {
  for (const char* text : {",\n", "\n,\n    ", "name: x\n, window_st]rt: 0.5}\n"}) {
    const std::string message = load_error(text);
    EXPECT_EQ(message.rfind(file() + ":", 0), 0u) << text << " -> " << message;
    EXPECT_NE(message, "no error") << text;
  }
}

TEST_F(ErrorsTest, AMultiLineStringWhereTheScenarioShouldBeIsReportedOnOneLine) {
  // From a fuzz_scenario_loader finding (issue 17): a document that is one multi-line string gave
  // "expected a mapping ..., got <the string>" with the string's newlines in the message.
  const std::string message = load_error("\"first line\n\n  second line\tand a tab\"\n");
  EXPECT_EQ(message, file() + ":1:1: expected a mapping of scenario keys at the top level, got \"first line\\nsecond line\\tand a tab\"");
  // A key with a newline in it, and a long value, stay on one line; the value is cut.
  const std::string key = load_error(std::string(kMinimal) + "\"plant\\nx\": 1\n");
  EXPECT_EQ(key.find('\n'), std::string::npos) << key;
  EXPECT_NE(key.find("unknown key 'plant\\nx'"), std::string::npos) << key;
  // A second finding: an extends path with a line break in it, quoted by its own message.
  const std::string extends = load_error("extends: first\n\n  second.yaml\n");
  EXPECT_EQ(extends.find('\n'), std::string::npos) << extends;
  EXPECT_NE(extends.find("\"first\\nsecond.yaml\""), std::string::npos) << extends;
  const std::string long_value = load_error(std::string(kMinimal) + "seed: " + std::string(500, '7') + "x\n");
  EXPECT_NE(long_value.find(std::string(200, '7') + "..."), std::string::npos) << long_value;
  EXPECT_EQ(long_value.find(std::string(201, '7')), std::string::npos) << long_value;
}

TEST_F(ErrorsTest, MoreThanOneDocument) {
  EXPECT_EQ(load_error(std::string(kMinimal) + "---\nname: u\n"),
            file() + ":4:1: expected a single YAML document, got 2 documents");
}

TEST_F(ErrorsTest, MissingScenarioFile) {
  ScratchDir scratch;
  const std::string missing = (scratch.path() / "nope.yaml").generic_string();
  EXPECT_EQ(error_of([&] { load_scenario(missing); }),
            missing + ": expected a readable scenario file, got no such file");
}

TEST_F(ErrorsTest, ErrorCarriesItsParts) {
  ScratchDir scratch;
  const auto path = scratch.write("p.yaml", std::string(kMinimal) + "analysis:\n  gain: 0\n");
  try {
    load_scenario(path);
    FAIL() << "no error";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.origin(), (Origin{path.generic_string(), 4, 9}));
    EXPECT_EQ(error.key_path(), "analysis.gain");
    EXPECT_EQ(error.expected(), "a number > 0");
    EXPECT_EQ(error.found(), "0");
  }
}

// ---- Messages that say what is wrong (issue 11, item 6) ----------------------------------------

TEST_F(ErrorsTest, ADirectoryOrADeviceIsNamedForWhatItIs) {
  EXPECT_EQ(error_of([] { load_scenario("/tmp"); }), "/tmp: expected a readable scenario file, got a directory");
  EXPECT_EQ(error_of([] { load_scenario("/dev/null"); }), "/dev/null: expected a readable scenario file, got a device, not a file");
  EXPECT_EQ(error_of([] { load_scenario("/nonexistent.yaml"); }), "/nonexistent.yaml: expected a readable scenario file, got no such file");
}

TEST_F(ErrorsTest, BinaryDataIsSaidToBeBinary) {
  static const char kBytes[] = "name: t\nexperiment: rakshit2020/plant_step\n\x7f" "ELF\0\x01\x02";
  const std::string message = load_error(std::string(kBytes, sizeof kBytes - 1));
  EXPECT_EQ(message, file() + ":3:1: expected a scenario file (YAML text), got binary data (a NUL byte on line 3)");
}

TEST_F(ErrorsTest, ATabInTheIndentationIsNamed) {
  const std::string message = load_error("name: t\nexperiment: rakshit2020/plant_step\nplant:\n\tmotor: 1\n");
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
  EXPECT_NE(message.find("(line 4 is indented with a tab: YAML allows only spaces in indentation)"), std::string::npos) << message;
}

TEST_F(ErrorsTest, AMisspeltChoiceSuggestsTheClosest) {
  const std::string message = load_error(std::string(kMinimal) + "analysis:\n  coefficients: exakt\n");
  EXPECT_EQ(message, file() + ":4:17: analysis.coefficients: expected one of exact, rounded_eq20, got exakt (did you mean 'exact'?)");
}

TEST_F(ErrorsTest, EveryIndependentErrorIsReportedOnALineOfItsOwn) {
  const std::string message = load_error(
      "name: t\n"
      "experiment: rakshit2020/plant_step\n"
      "seed: -1\n"
      "plant:\n"
      "  motor:\n"
      "    armature_resistance: -3\n"
      "analysis:\n"
      "  lamda: 2\n");
  EXPECT_EQ(message, file() + ":3:7: seed: expected an integer >= 0, got -1\n" + file() +
                         ":6:26: plant.motor.armature_resistance: expected a number > 0 (ohm), got -3\n" + file() +
                         ":8:3: analysis.lamda: unknown key 'lamda' (did you mean 'lambda'?)");
}

TEST_F(ErrorsTest, AMisspeltRequiredKeyIsOneErrorNotTwo) {
  const std::string message = load_error("nme: t\nexperiment: rakshit2020/plant_step\n");
  EXPECT_EQ(message, file() + ":1:1: nme: unknown key 'nme' (did you mean 'name'?)");
}

TEST_F(ErrorsTest, ManyErrorsAreCappedWithACount) {
  std::string text = std::string(kMinimal);
  for (int i = 0; i < 25; ++i) text += "unknown_key_" + std::to_string(i) + ": 1\n";
  const std::string message = load_error(text);
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 20);  // 20 errors, then the count
  EXPECT_NE(message.find("... and 5 more errors"), std::string::npos) << message;
}

}  // namespace
}  // namespace bcisim::scenario
