#pragma once
// How `bcisim regress` compares a run with its baseline: results/baselines/tolerances.yaml.
//
// Runs are deterministic, so every value is compared exactly unless a rule says otherwise:
//
//   tolerances:                       # the first rule that matches a value applies
//     - metric: "analysis.**"         # glob on the path (path_pattern.hpp); quote it in YAML
//       scenario: "plant"             # glob on the suite file's name (default "*"; '*' any text)
//       absolute: 1.0e-12             # |now - baseline| <= max(absolute, relative * |baseline|)
//       relative: 1.0e-9
//     - metric: "files/**"            # the digests of the output files
//       ignore: true                  # reported, never a regression
//   significance:                     # is a moved mean outside its own noise?
//     - metric: control.ess_pct.mean  # glob on the path of a mean in metrics.json
//       scenario: "closed_loop_*"
//       column: ess_pct               # trials.csv column whose cells are the values averaged
//       where: {status: "!failed*"}   # rows kept: column -> glob ('*' any text), '!' keeps the rows
//                                     # not matching
//       scale: 1                      # metric = scale * mean(column) (100 for a rate in %)
//       alpha: 0.01                   # significant when Welch's p < alpha
//       decide: exact                 # exact: the verdict is shown beside the exact comparison;
//                                     # significance: only a significant move is a regression
//
// Bad input (unknown key, wrong type, negative tolerance, alpha outside (0, 1)) throws
// scenario::ScenarioError with the file:line:col of the value.
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/scenario/origin.hpp"
#include "engine/scenario/schema.hpp"

namespace bcisim::run::regression {

struct ToleranceRule {
  std::string metric;
  std::string scenario = "*";
  double absolute = 0.0;
  double relative = 0.0;
  bool ignore = false;
  scenario::Origin origin;  // where the rule is written, for reports

  // Whether a numeric move from `baseline` to `now` is within this rule's tolerance.
  bool allows(double baseline, double now) const;
};

template <class V>
void visit_fields(V& v, ToleranceRule& r) {
  v.string("metric", r.metric, {.required = true, .doc = "Glob on the value's path (* one segment, ** any)"});
  v.string("scenario", r.scenario, {.doc = "Glob on the suite file's name"});
  v.number("absolute", r.absolute, {.min = 0, .doc = "Allowed absolute change"});
  v.number("relative", r.relative, {.min = 0, .doc = "Allowed change relative to |baseline|"});
  v.boolean("ignore", r.ignore, {.doc = "Report a change, never count it as a regression"});
}

enum class Decide { kExact, kSignificance };
inline constexpr std::array<scenario::EnumChoice<Decide>, 2> kDecideChoices{{
    {Decide::kExact, "exact", "the exact (or tolerance) comparison decides; the significance verdict is shown beside it"},
    {Decide::kSignificance, "significance", "a moved mean is a regression only when the move is significant"},
}};

struct RowFilter {
  std::string column;
  std::string pattern;  // glob; a leading '!' negates
  bool negate = false;
  bool keeps(std::string_view cell) const;
};

struct SignificanceRule {
  std::string metric;
  std::string scenario = "*";
  std::string column;
  std::vector<RowFilter> where;
  double scale = 1.0;
  double alpha = 0.01;
  Decide decide = Decide::kExact;
  scenario::Origin origin;
};

template <class V>
void visit_fields(V& v, SignificanceRule& r) {
  v.string("metric", r.metric, {.required = true, .doc = "Glob on the path of a mean in metrics.json"});
  v.string("scenario", r.scenario, {.doc = "Glob on the suite file's name"});
  v.string("column", r.column, {.required = true, .doc = "trials.csv column whose cells are the averaged values"});
  v.number("scale", r.scale, {.min = 0, .min_exclusive = true, .doc = "metric = scale * mean(column)"});
  v.number("alpha", r.alpha, {.min = 0, .min_exclusive = true, .max = 1, .max_exclusive = true, .doc = "Significance level of Welch's test"});
  v.enumeration("decide", r.decide, {.choices = kDecideChoices, .doc = "Which verdict decides"});
}

struct Tolerances {
  std::string file;  // as shown in reports; empty: no file (everything exact)
  std::vector<ToleranceRule> rules;
  std::vector<SignificanceRule> significance;

  // The first rule matching (scenario, path), or nullptr (exact).
  const ToleranceRule* rule_for(std::string_view scenario, std::string_view path) const;
};

// Reads a tolerance file. Throws scenario::ScenarioError (file:line:col, key, expected).
Tolerances load_tolerances(const std::filesystem::path& file);

}  // namespace bcisim::run::regression
