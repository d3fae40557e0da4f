#pragma once
// One scenario of the regression suite: its run against its baseline (DESIGN.md, "Testing":
// golden regression of results/baselines/ in CI).
//
// Compared, each as one value with a path:
//   - every leaf of metrics.json (metric_leaves.hpp);
//   - every other output file of the run by its SHA-256, as "files/<name>" (events.jsonl,
//     scenario.resolved.yaml, root_locus.csv, s00/eeg.edf, ...), against the baseline's
//     files.sha256; trials.csv and metrics.json are kept whole in the baseline and compared
//     through the metrics and the significance tests instead.
// Verdicts: equal; within tolerance (a rule allowed the move); ignored (a rule says so); changed,
// added, removed (regressions). A number that became null (NaN or no value), a missing file and a
// run that failed are regressions too.
//
// Beside the exact verdict, each significance rule gives a noise verdict for a mean: Welch's
// t-test between the baseline's and the run's trials.csv values behind that mean (the values
// are first checked to reproduce the metric, so a rule that picks the wrong rows or column is
// reported, not trusted).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/run/regression/tolerances.hpp"

namespace bcisim::run::regression {

enum class Verdict { kEqual, kWithinTolerance, kIgnored, kChanged, kAdded, kRemoved };
const char* to_string(Verdict v);

struct ValueComparison {
  std::string path;
  std::optional<nlohmann::ordered_json> baseline;  // absent: added
  std::optional<nlohmann::ordered_json> now;       // absent: removed
  Verdict verdict = Verdict::kEqual;
  const ToleranceRule* rule = nullptr;  // the rule applied, if any
  bool regression = false;              // counts against the run (after any significance gate)
  std::string note;                     // e.g. "gated by significance: inside noise"
};

enum class NoiseVerdict { kInsideNoise, kSignificant, kNotTestable };
const char* to_string(NoiseVerdict v);

struct SignificanceComparison {
  std::string metric;
  const SignificanceRule* rule = nullptr;
  double baseline_value = 0.0, now_value = 0.0;  // the metric in the two metrics.json
  int n_baseline = 0, n_now = 0;
  double p_value = 1.0;
  NoiseVerdict verdict = NoiseVerdict::kNotTestable;
  std::string note;  // why not testable
};

struct ScenarioComparison {
  std::string scenario;  // the suite file's name without .yaml
  std::string failure;   // non-empty: no comparison possible (no baseline, the run failed, ...)
  bool missing_baseline = false;  // the failure is that no baseline exists yet
  std::vector<ValueComparison> values;
  std::vector<SignificanceComparison> significance;

  bool regressed() const;
  std::size_t count(Verdict v) const;
  std::size_t regressions() const;  // values counted as regressions (+1 for a failure)
};

// The run directory (a complete `bcisim run` output) against the baseline directory
// (metrics.json, trials.csv, files.sha256). Never throws for a bad run or baseline: that is
// the comparison's failure.
ScenarioComparison compare_with_baseline(const std::string& scenario, const std::filesystem::path& run_dir,
                                         const std::filesystem::path& baseline_dir, const Tolerances& tolerances);

// The files of a run whose digests a baseline keeps: every regular file below run_dir but
// metrics.json and trials.csv, as (relative path with '/', SHA-256), sorted by path.
std::vector<std::pair<std::string, std::string>> digest_run_files(const std::filesystem::path& run_dir);
// files.sha256 as `sha256sum` writes it ("<hex>  <path>\n"), and read back.
std::string format_digests(const std::vector<std::pair<std::string, std::string>>& digests);
std::vector<std::pair<std::string, std::string>> parse_digests(const std::string& text, const std::string& where);

}  // namespace bcisim::run::regression
