// --set key.path=value: values parsed as YAML, applied before typed reading, errors located at
// "--set[N]:1:COL".

#include <gtest/gtest.h>

#include "engine/scenario/overrides.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/scenario/test_support.hpp"

namespace bcisim::scenario {
namespace {

using testing::error_of;
using testing::kMinimal;
using testing::ScratchDir;

class OverridesTest : public ::testing::Test {
 protected:
  OverridesTest() : file_(scratch_.write("s.yaml", std::string(kMinimal) +
                                                       "analysis:\n"
                                                       "  lambda: 0.5\n")) {}
  Scenario load(const std::vector<std::string>& sets) { return load_scenario(file_, sets); }
  std::string load_error(const std::vector<std::string>& sets) {
    return error_of([&] { load(sets); });
  }

  ScratchDir scratch_;
  std::filesystem::path file_;
};

TEST_F(OverridesTest, ValuesAreParsedAsYaml) {
  const Scenario scenario = load({"plant.motor.armature_resistance=2.5", "analysis.lambda=1e-3",
                                  "step_response.trace=true", "description=\"a: b\"",
                                  "analysis.root_locus.points=1e3", "seed=18446744073709551615",
                                  "analysis.coefficients=rounded_eq20"});
  EXPECT_EQ(scenario.plant.motor.armature_resistance, 2.5);
  EXPECT_EQ(scenario.rakshit2020.analysis.lambda, 1e-3);
  EXPECT_TRUE(scenario.step_response.trace);
  EXPECT_EQ(scenario.description, "a: b");
  EXPECT_EQ(scenario.rakshit2020.analysis.root_locus.points, 1000);
  EXPECT_EQ(scenario.seed, 18446744073709551615ULL);
  EXPECT_EQ(scenario.rakshit2020.analysis.coefficients, rakshit2020::Coefficients::kRoundedEq20);
  // Untouched keys keep the file's values or the defaults.
  EXPECT_EQ(scenario.plant.motor.torque_constant, 0.06);
}

TEST_F(OverridesTest, CreatesMissingSections) {
  // The file has no plant section at all.
  const Scenario scenario = load({"plant.solver.max_internal_steps=5"});
  EXPECT_EQ(scenario.plant.solver.max_internal_steps, 5);
  EXPECT_EQ(scenario.plant.solver.relative_tolerance, 1e-10);
}

TEST_F(OverridesTest, LaterOptionWins) {
  EXPECT_EQ(load({"analysis.gain=2", "analysis.gain=3"}).rakshit2020.analysis.gain, 3);
}

TEST_F(OverridesTest, ListValue) {
  const Override parsed = parse_override("a.b=[1, 2.5]", 1);
  ASSERT_EQ(parsed.value.kind, Tree::Kind::kSequence);
  ASSERT_EQ(parsed.value.items.size(), 2u);
  EXPECT_EQ(parsed.value.items[1].scalar, "2.5");
  EXPECT_EQ(parsed.value.items[1].origin, (Origin{"--set[1]", 1, 9}));
  ASSERT_EQ(parsed.path.size(), 2u);
  EXPECT_EQ(parsed.path[1].key, "b");
  EXPECT_EQ(parsed.path[1].column, 3);
}

TEST_F(OverridesTest, MissingEquals) {
  EXPECT_EQ(load_error({"analysis.gain"}),
            "--set[1]:1:1: expected key.path=value, got \"analysis.gain\" (no '=')");
}

TEST_F(OverridesTest, AMalformedValueEndingInANulIsLocatedWithinTheOptionOnOneLine) {
  // From a fuzz_overrides finding (issue 17): yaml-cpp put the error's mark two columns past the
  // end of the value (at the NUL), and its message held the raw control character.
  const std::string set("controller.lambda=\"\\\x04\"\x01", 23);
  const std::string message = load_error({set});
  EXPECT_EQ(message.rfind("--set[1]:1:", 0), 0u) << message;
  const int column = std::stoi(message.substr(std::string("--set[1]:1:").size()));
  EXPECT_GE(column, 19);
  EXPECT_LE(column, static_cast<int>(set.size()) + 1) << message;
  EXPECT_NE(message.find("malformed YAML value"), std::string::npos) << message;
  for (const char c : message) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << message;
}

TEST_F(OverridesTest, EmptyKey) {
  EXPECT_EQ(load_error({"seed=2", "=3"}), "--set[2]:1:1: expected a key path before '=', got nothing");
}

TEST_F(OverridesTest, EmptyPathSegment) {
  EXPECT_EQ(load_error({"plant..x=1"}),
            "--set[1]:1:7: plant..x: expected a key name between dots, got an empty path segment");
}

TEST_F(OverridesTest, UnknownKeyPathPointsAtTheSegment) {
  EXPECT_EQ(load_error({"seed=2", "plant.motr.x=1"}),
            "--set[2]:1:7: plant.motr: unknown key 'motr' (did you mean 'motor'?)");
  EXPECT_EQ(load_error({"sed=2"}), "--set[1]:1:1: sed: unknown key 'sed' (did you mean 'seed'?)");
}

TEST_F(OverridesTest, WrongTypePointsAtTheValue) {
  EXPECT_EQ(load_error({"plant.motor.armature_resistance=abc"}),
            "--set[1]:1:33: plant.motor.armature_resistance: expected a number > 0 (ohm), got abc");
  EXPECT_EQ(load_error({"plant=3"}),
            "--set[1]:1:7: plant: expected a mapping (a section of keys), got 3");
}

TEST_F(OverridesTest, OutOfRangeOverrideOfAFileValuePointsAtTheOption) {
  // analysis.lambda is in the file (line 4); the bad value comes from the option.
  EXPECT_EQ(load_error({"analysis.lambda=-1"}),
            "--set[1]:1:17: analysis.lambda: expected a number > 0 (1/s), got -1");
  EXPECT_EQ(load_error({"seed=-1"}), "--set[1]:1:6: seed: expected an integer >= 0, got -1");
}

TEST_F(OverridesTest, EmptyValueIsNull) {
  EXPECT_EQ(load_error({"analysis.gain="}),
            "--set[1]:1:15: analysis.gain: expected a number > 0, got nothing (null)");
}

TEST_F(OverridesTest, SettingBelowAScalarReplacesIt) {
  EXPECT_EQ(load_error({"seed.x=1"}),
            "--set[1]:1:1: seed: expected an integer >= 0, got a mapping");
}

TEST_F(OverridesTest, MalformedValue) {
  EXPECT_EQ(load_error({"analysis.gain=[1, 2"}),
            "--set[1]:1:15: analysis.gain: malformed YAML value: end of sequence flow not found");
}

}  // namespace
}  // namespace bcisim::scenario
