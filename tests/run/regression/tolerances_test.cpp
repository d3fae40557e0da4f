// results/baselines/tolerances.yaml: the rules as read, and bad input located at file:line:col.
#include <gtest/gtest.h>

#include "engine/run/regression/tolerances.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "tests/run/regression/regression_test_support.hpp"

using namespace bcisim::run::regression;
using bcisim::regression_test::scratch;
using bcisim::regression_test::write;
using bcisim::scenario::ScenarioError;

namespace {

std::string error_of(const std::string& yaml) {
  const auto file = scratch("tolerances") / "tolerances.yaml";
  write(file, yaml);
  try {
    load_tolerances(file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

ToleranceRule rule(const std::string& metric, double absolute, double relative) {
  ToleranceRule r;
  r.metric = metric;
  r.absolute = absolute;
  r.relative = relative;
  return r;
}

}  // namespace

TEST(Tolerances, RulesAndSignificanceTestsAreRead) {
  const auto file = scratch("tolerances_ok") / "tolerances.yaml";
  write(file, R"(tolerances:
  - metric: "analysis.**"
    scenario: plant
    relative: 1.0e-9
  - {metric: "files/**", ignore: true}
significance:
  - metric: control.ess_pct.mean
    scenario: "closed_loop_*"
    column: ess_pct
    where: {status: "!failed*", link: "2"}
  - {metric: control.success_pct, column: success, scale: 100, alpha: 0.05, decide: significance}
)");
  const Tolerances t = load_tolerances(file);
  ASSERT_EQ(t.rules.size(), 2u);
  EXPECT_EQ(t.rules[0].metric, "analysis.**");
  EXPECT_EQ(t.rules[0].scenario, "plant");
  EXPECT_EQ(t.rules[0].relative, 1e-9);
  EXPECT_EQ(t.rules[0].origin.line, 2);
  EXPECT_TRUE(t.rules[1].ignore);
  EXPECT_EQ(t.rules[1].scenario, "*");
  ASSERT_EQ(t.significance.size(), 2u);
  const SignificanceRule& s = t.significance[0];
  EXPECT_EQ(s.column, "ess_pct");
  ASSERT_EQ(s.where.size(), 2u);
  EXPECT_EQ(s.where[0].column, "status");
  EXPECT_TRUE(s.where[0].negate);
  EXPECT_EQ(s.where[0].pattern, "failed*");
  EXPECT_FALSE(s.where[0].keeps("failed: joint 2 at 2.35 rad"));
  EXPECT_TRUE(s.where[0].keeps("ok"));
  EXPECT_EQ(s.alpha, 0.01);
  EXPECT_EQ(s.decide, Decide::kExact);
  EXPECT_EQ(t.significance[1].scale, 100.0);
  EXPECT_EQ(t.significance[1].decide, Decide::kSignificance);
}

TEST(Tolerances, TheFirstMatchingRuleApplies) {
  Tolerances t;
  t.rules.push_back(rule("control.ess_pct.mean", 0.5, 0.0));
  t.rules.push_back(rule("control.**", 0.0, 0.1));
  EXPECT_EQ(t.rule_for("x", "control.ess_pct.mean"), &t.rules[0]);
  EXPECT_EQ(t.rule_for("x", "control.ess_pct.sd"), &t.rules[1]);
  EXPECT_EQ(t.rule_for("x", "analysis.gain"), nullptr);
  EXPECT_TRUE(t.rules[0].allows(10.0, 10.5));
  EXPECT_FALSE(t.rules[0].allows(10.0, 10.51));
  EXPECT_TRUE(t.rules[1].allows(-10.0, -11.0));  // relative to |baseline|
  EXPECT_FALSE(t.rules[1].allows(-10.0, -11.01));
}

TEST(Tolerances, AnUnknownKeyIsLocatedWithASuggestion) {
  const std::string e = error_of("tolerances:\n  - metric: control.ess_pct.mean\n    relativ: 0.1\n");
  EXPECT_NE(e.find("tolerances.yaml:3:5: tolerances[0].relativ: unknown key 'relativ' (did you mean 'relative'?)"), std::string::npos) << e;
  const std::string top = error_of("tolerance:\n  - {metric: x, relative: 0.1}\n");
  EXPECT_NE(top.find("tolerances.yaml:1:1: tolerance: unknown key 'tolerance' (did you mean 'tolerances'?)"), std::string::npos) << top;
}

TEST(Tolerances, ANegativeToleranceIsLocated) {
  const std::string e = error_of("tolerances:\n  - metric: control.ess_pct.mean\n    absolute: -0.5\n");
  EXPECT_NE(e.find("tolerances.yaml:3:15: tolerances[0].absolute: expected a number >= 0"), std::string::npos) << e;
  EXPECT_NE(e.find("got -0.5"), std::string::npos) << e;
}

TEST(Tolerances, OtherBadInputIsLocated) {
  EXPECT_NE(error_of("tolerances:\n  - {metric: x}\n").find("tolerances.yaml:2:5: tolerances[0]: a rule needs absolute, relative or ignore"),
            std::string::npos);
  EXPECT_NE(error_of("significance:\n  - {metric: x, column: c, alpha: 1.5}\n").find("tolerances.yaml:2:35: significance[0].alpha: expected a number in (0, 1), got 1.5"),
            std::string::npos);
  EXPECT_NE(error_of("significance:\n  - {metric: x}\n").find("tolerances.yaml:2:5: significance[0].column: missing required key 'column'"), std::string::npos);
  EXPECT_NE(error_of("significance:\n  - {metric: x, column: c, where: [a]}\n").find("significance[0].where: expected a mapping"), std::string::npos);
  EXPECT_NE(error_of("significance:\n  - {metric: x, column: c, decide: maybe}\n").find("expected one of exact, significance"), std::string::npos);
  EXPECT_NE(error_of("tolerances: {metric: x}\n").find("tolerances.yaml:1:13: tolerances: expected a list of rules"), std::string::npos)
      << error_of("tolerances: {metric: x}\n");
  EXPECT_NE(error_of("tolerances:\n  - metric: \"\"\n    ignore: true\n").find("tolerances[0].metric: expected a non-empty pattern"), std::string::npos);
}
