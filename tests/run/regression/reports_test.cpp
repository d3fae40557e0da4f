// The reports of bcisim regress: values shown so that differences show, the noise verdict's
// wording, a JUnit file with one failure per regressed value, deterministic JSON.
#include <gtest/gtest.h>

#include "engine/run/regression/reports.hpp"

using namespace bcisim::run::regression;
using nlohmann::ordered_json;

namespace {

SuiteReport sample_report() {
  SuiteReport r;
  r.suite_dir = "scenarios/regression";
  r.baselines_dir = "results/baselines";
  ScenarioComparison ok;
  ok.scenario = "plant";
  ok.values.push_back({.path = "analysis.gain", .baseline = ordered_json(1.0), .now = ordered_json(1.0), .verdict = Verdict::kEqual, .rule = nullptr, .regression = false, .note = ""});
  ScenarioComparison bad;
  bad.scenario = "closed_loop_<x>";
  bad.values.push_back({.path = "control.ess_pct.mean", .baseline = ordered_json(13.8), .now = ordered_json(14.1),
                        .verdict = Verdict::kChanged, .rule = nullptr, .regression = true, .note = ""});
  bad.values.push_back({.path = "control.success_pct", .baseline = ordered_json(9.3), .now = ordered_json(4.0),
                        .verdict = Verdict::kChanged, .rule = nullptr, .regression = true, .note = ""});
  bad.values.push_back({.path = "note & \"quote\"", .baseline = std::nullopt, .now = ordered_json("x"), .verdict = Verdict::kAdded, .rule = nullptr, .regression = true, .note = ""});
  static SignificanceRule rule;
  SignificanceComparison s{.metric = "control.ess_pct.mean", .rule = &rule, .baseline_value = 13.8, .now_value = 14.1, .n_baseline = 90,
                           .n_now = 90, .p_value = 0.62, .verdict = NoiseVerdict::kInsideNoise, .note = ""};
  bad.significance.push_back(s);
  r.scenarios = {ok, bad};
  r.wall_s = {0.5, 12.25};
  return r;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(Reports, ValuesAreShownWithEnoughDigitsToDiffer) {
  const ordered_json a = 1.0000001, b = 1.0000002;
  EXPECT_NE(display_value(a, &b), display_value(b, &a));
  EXPECT_EQ(display_value(ordered_json(13.8)), "13.8");
  EXPECT_EQ(display_value(ordered_json(nullptr)), "null");
  EXPECT_EQ(display_value(ordered_json(std::string(64, 'a'))), std::string(12, 'a'));
  ValueComparison v;
  v.baseline = ordered_json(9.3);
  v.now = ordered_json(4.0);
  v.verdict = Verdict::kChanged;
  EXPECT_EQ(display_change(v), "-5.3 (-57 %)");
}

TEST(Reports, TheNoiseVerdictSaysWhetherAMoveIsOutsideItsNoise) {
  SignificanceComparison s;
  s.verdict = NoiseVerdict::kInsideNoise;
  s.p_value = 0.62;
  s.n_baseline = s.n_now = 90;
  EXPECT_EQ(display_noise(s), "inside noise (p = 0.62, n 90 -> 90)");
  s.verdict = NoiseVerdict::kSignificant;
  s.p_value = 1e-5;
  EXPECT_EQ(display_noise(s), "significant (p < 0.001, n 90 -> 90)");
  s.verdict = NoiseVerdict::kNotTestable;
  s.note = "fewer than 2 values";
  EXPECT_EQ(display_noise(s), "not testable: fewer than 2 values");
}

TEST(Reports, JunitHasATestCasePerScenarioAndAFailurePerRegressedValue) {
  const std::string xml = junit_report(sample_report());
  EXPECT_EQ(occurrences(xml, "<testcase "), 2u);
  EXPECT_EQ(occurrences(xml, "<failure "), 3u);
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("name=\"closed_loop_&lt;x&gt;\""), std::string::npos);
  EXPECT_NE(xml.find("note &amp; &quot;quote&quot;"), std::string::npos);
  EXPECT_NE(xml.find("inside noise (p = 0.62"), std::string::npos);
}

TEST(Reports, MarkdownAndTextNameTheMovedValuesAndTheNoiseVerdict) {
  const SuiteReport r = sample_report();
  const std::string md = markdown_report(r);
  EXPECT_NE(md.find("**Regressed.**"), std::string::npos);
  EXPECT_NE(md.find("| `control.success_pct` | 9.3 | 4 | -5.3 (-57 %) | **changed** |"), std::string::npos) << md;
  EXPECT_NE(md.find("inside noise (p = 0.62, n 90 -> 90)"), std::string::npos);
  const std::string text = text_report(r, false);
  EXPECT_NE(text.find("plant: 1 value: 1 equal -> ok"), std::string::npos) << text;  // singular
  EXPECT_EQ(text.find("analysis.gain"), std::string::npos);  // equal values only with --all
  EXPECT_NE(text_report(r, true).find("analysis.gain"), std::string::npos);
  EXPECT_NE(text.find("REGRESSED (3)"), std::string::npos);
}

TEST(Reports, JsonHasNoTimesSoTheSameComparisonGivesTheSameBytes) {
  SuiteReport a = sample_report(), b = sample_report();
  b.wall_s = {99.0, 1.0};
  EXPECT_EQ(json_report(a), json_report(b));
  const auto j = ordered_json::parse(json_report(a));
  EXPECT_TRUE(j["regressed"].get<bool>());
  EXPECT_EQ(j["scenarios"][1]["significance"][0]["verdict"], "inside noise");
}
