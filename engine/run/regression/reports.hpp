#pragma once
// What `bcisim regress` writes: the table on stdout, report.md (for a CI job's summary page),
// junit.xml (one test case per scenario, one <failure> per regressed value; the Jenkins/GitLab
// JUnit schema allows several) and regress.json (every comparison, for scripts).
#include <string>
#include <vector>

#include "engine/run/regression/comparison.hpp"

namespace bcisim::run::regression {

struct SuiteReport {
  std::string suite_dir;
  std::string baselines_dir;
  std::string tolerances_file;  // empty: none (everything exact)
  std::vector<std::string> set_overrides;
  std::vector<ScenarioComparison> scenarios;
  std::vector<double> wall_s;  // per scenario, the run's wall-clock time (reports only, never a metric)

  bool regressed() const;
};

// How a value is shown: numbers with 6 significant digits (more when that would hide a
// difference from `other`), strings in quotes (digests shortened to 12 hex digits), null.
std::string display_value(const nlohmann::ordered_json& value, const nlohmann::ordered_json* other = nullptr);
// "+0.3 (+2.17 %)" for two numbers; empty otherwise.
std::string display_change(const ValueComparison& v);
// "inside noise (p = 0.62)", "significant (p < 0.001)", "not testable: <why>".
std::string display_noise(const SignificanceComparison& s);

// The stdout table: a line per scenario, the values that are not equal (the first 40 of each
// scenario), every significance test. `all` lists every value, equal ones included.
std::string text_report(const SuiteReport& report, bool all);
std::string markdown_report(const SuiteReport& report);
std::string junit_report(const SuiteReport& report);
// Deterministic (no times): the same runs give the same bytes.
std::string json_report(const SuiteReport& report);

}  // namespace bcisim::run::regression
