#include "engine/run/regression/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/run/csv.hpp"
#include "engine/run/file_digest.hpp"
#include "engine/run/regression/metric_leaves.hpp"
#include "engine/run/regression/path_pattern.hpp"
#include "models/ml/t_test.hpp"

namespace bcisim::run::regression {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

constexpr const char* kMetricsFile = "metrics.json";
constexpr const char* kTrialsFile = "trials.csv";
constexpr const char* kDigestsFile = "files.sha256";

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ordered_json read_json(const fs::path& file) {
  try {
    return ordered_json::parse(read_text(file));
  } catch (const ordered_json::exception& e) {  // a syntax error, or a number beyond a double
    throw std::runtime_error(file.string() + " is not valid JSON: " + e.what());
  }
}

bool same_value(const ordered_json& a, const ordered_json& b) {
  if (a.is_number() && b.is_number()) return a.get<double>() == b.get<double>();
  return a == b;
}

// The values behind a mean: the numeric cells of the rule's column in the rows its filters keep.
struct Sample {
  std::vector<double> values;
  double abs_mean = 0.0;
  std::string error;
};

Sample sample_of(const CsvTable& table, const SignificanceRule& rule) {
  Sample s;
  const std::size_t column = table.column(rule.column);
  if (column == CsvTable::npos) {
    s.error = "trials.csv has no column '" + rule.column + "'";
    return s;
  }
  std::vector<std::size_t> filter_columns;
  for (const RowFilter& f : rule.where) {
    const std::size_t c = table.column(f.column);
    if (c == CsvTable::npos) {
      s.error = "trials.csv has no column '" + f.column + "' (where)";
      return s;
    }
    filter_columns.push_back(c);
  }
  for (const auto& row : table.rows) {
    bool kept = true;
    for (std::size_t k = 0; k < rule.where.size() && kept; ++k) kept = rule.where[k].keeps(row[filter_columns[k]]);
    if (!kept || row[column].empty()) continue;
    char* end = nullptr;
    const double v = std::strtod(row[column].c_str(), &end);
    if (end != row[column].c_str() + row[column].size() || !std::isfinite(v)) {
      s.error = "trials.csv column '" + rule.column + "' holds '" + row[column] + "', not a number";
      return s;
    }
    s.values.push_back(v);
    s.abs_mean += std::fabs(v);
  }
  if (!s.values.empty()) s.abs_mean /= static_cast<double>(s.values.size());
  return s;
}

// Whether scale * mean(sample) reproduces the metric. trials.csv holds 6 significant digits, so
// the mean may differ from metrics.json's by a few parts in 1e6 of the values' size.
bool reproduces(const Sample& s, double scale, double metric) {
  if (s.values.empty()) return false;
  double mean = 0.0;
  for (double v : s.values) mean += v;
  mean /= static_cast<double>(s.values.size());
  return std::fabs(scale * mean - metric) <= 1e-5 * scale * s.abs_mean + 1e-12;
}

void compare_significance(const std::string& scenario, const ordered_json& base_metrics, const ordered_json& now_metrics,
                          const std::optional<CsvTable>& base_trials, const std::optional<CsvTable>& now_trials,
                          const std::string& trials_error, const Tolerances& tolerances, ScenarioComparison& out) {
  const std::vector<MetricLeaf> base_leaves = metric_leaves(base_metrics);
  std::map<std::string, const ordered_json*> now_by_path;
  const std::vector<MetricLeaf> now_leaves = metric_leaves(now_metrics);
  for (const MetricLeaf& l : now_leaves) now_by_path[l.path] = &l.value;
  for (const SignificanceRule& rule : tolerances.significance) {
    if (!matches_text_glob(rule.scenario, scenario)) continue;
    for (const MetricLeaf& leaf : base_leaves) {
      if (!matches_pattern(rule.metric, leaf.path)) continue;
      const auto it = now_by_path.find(leaf.path);
      if (it == now_by_path.end() || !leaf.value.is_number() || !it->second->is_number()) continue;
      SignificanceComparison sc;
      sc.metric = leaf.path;
      sc.rule = &rule;
      sc.baseline_value = leaf.value.get<double>();
      sc.now_value = it->second->get<double>();
      if (!base_trials || !now_trials) {
        sc.note = trials_error;
        out.significance.push_back(std::move(sc));
        continue;
      }
      const Sample a = sample_of(*base_trials, rule);
      const Sample b = sample_of(*now_trials, rule);
      sc.n_baseline = static_cast<int>(a.values.size());
      sc.n_now = static_cast<int>(b.values.size());
      if (!a.error.empty() || !b.error.empty()) {
        sc.note = a.error.empty() ? b.error : a.error;
      } else if (a.values.size() < 2 || b.values.size() < 2) {
        sc.note = "fewer than 2 values (" + std::to_string(a.values.size()) + " and " + std::to_string(b.values.size()) + ")";
      } else if (!reproduces(a, rule.scale, sc.baseline_value) || !reproduces(b, rule.scale, sc.now_value)) {
        sc.note = "the trials.csv values do not reproduce the metric (check the rule's column, where and scale)";
      } else {
        const ml::WelchTestResult w = ml::welch_t_test(a.values, b.values);
        sc.p_value = w.p_value;
        sc.verdict = w.p_value < rule.alpha ? NoiseVerdict::kSignificant : NoiseVerdict::kInsideNoise;
      }
      out.significance.push_back(std::move(sc));
    }
  }
  // decide: significance -> a moved mean inside its noise is not a regression.
  for (const SignificanceComparison& s : out.significance) {
    if (s.rule->decide != Decide::kSignificance) continue;
    for (ValueComparison& v : out.values) {
      if (v.path != s.metric || v.verdict != Verdict::kChanged) continue;
      if (s.verdict == NoiseVerdict::kInsideNoise) {
        v.regression = false;
        v.note = "inside noise, and decided by significance";
      } else if (s.verdict == NoiseVerdict::kNotTestable) {
        v.note = "decided exactly: the significance test was not possible";
      }
    }
  }
}

void compare_value(const std::string& scenario, const std::string& path, const ordered_json* base, const ordered_json* now,
                   const Tolerances& tolerances, ScenarioComparison& out) {
  ValueComparison v;
  v.path = path;
  if (base != nullptr) v.baseline = *base;
  if (now != nullptr) v.now = *now;
  if (base != nullptr && now != nullptr && same_value(*base, *now)) {
    v.verdict = Verdict::kEqual;
    out.values.push_back(std::move(v));
    return;
  }
  v.rule = tolerances.rule_for(scenario, path);
  if (base == nullptr) v.verdict = Verdict::kAdded;
  else if (now == nullptr) v.verdict = Verdict::kRemoved;
  else v.verdict = Verdict::kChanged;
  if (v.rule != nullptr && v.rule->ignore) {
    v.verdict = Verdict::kIgnored;
  } else if (v.rule != nullptr && v.verdict == Verdict::kChanged && base->is_number() && now->is_number() &&
             v.rule->allows(base->get<double>(), now->get<double>())) {
    v.verdict = Verdict::kWithinTolerance;
  }
  v.regression = v.verdict == Verdict::kChanged || v.verdict == Verdict::kAdded || v.verdict == Verdict::kRemoved;
  if (now != nullptr && now->is_null() && base != nullptr && base->is_number()) v.note = "now null: NaN or no value";
  out.values.push_back(std::move(v));
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kEqual: return "equal";
    case Verdict::kWithinTolerance: return "within tolerance";
    case Verdict::kIgnored: return "ignored";
    case Verdict::kChanged: return "changed";
    case Verdict::kAdded: return "added";
    case Verdict::kRemoved: return "removed";
  }
  return "?";
}

const char* to_string(NoiseVerdict v) {
  switch (v) {
    case NoiseVerdict::kInsideNoise: return "inside noise";
    case NoiseVerdict::kSignificant: return "significant";
    case NoiseVerdict::kNotTestable: return "not testable";
  }
  return "?";
}

bool ScenarioComparison::regressed() const { return regressions() > 0; }

std::size_t ScenarioComparison::count(Verdict v) const {
  return static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [v](const ValueComparison& c) { return c.verdict == v; }));
}

std::size_t ScenarioComparison::regressions() const {
  const auto n = static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [](const ValueComparison& c) { return c.regression; }));
  return n + (failure.empty() ? 0 : 1);
}

std::vector<std::pair<std::string, std::string>> digest_run_files(const fs::path& run_dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(run_dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = e.path().lexically_relative(run_dir).generic_string();
    if (rel == kMetricsFile) continue;
    out.emplace_back(rel, sha256_hex_of_file(e.path()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string format_digests(const std::vector<std::pair<std::string, std::string>>& digests) {
  std::string out;
  for (const auto& [path, hex] : digests) out += hex + "  " + path + "\n";
  return out;
}

std::vector<std::pair<std::string, std::string>> parse_digests(const std::string& text, const std::string& where) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    if (line.size() < 67 || line[64] != ' ' || line[65] != ' ' ||
        line.find_first_not_of("0123456789abcdef") < 64) {
      throw std::runtime_error(where + ":" + std::to_string(number) + ": expected '<64 hex digits>  <file>'");
    }
    out.emplace_back(line.substr(66), line.substr(0, 64));
  }
  return out;
}

ScenarioComparison compare_with_baseline(const std::string& scenario, const fs::path& run_dir, const fs::path& baseline_dir,
                                         const Tolerances& tolerances) {
  ScenarioComparison out;
  out.scenario = scenario;
  try {
    if (!fs::is_directory(baseline_dir)) {
      out.failure = "no baseline " + baseline_dir.string() + " (bcisim regress --update --reason TEXT writes it)";
      out.missing_baseline = true;
      return out;
    }
    if (!fs::is_regular_file(run_dir / kMetricsFile)) {
      out.failure = "the run left no " + (run_dir / kMetricsFile).string();
      return out;
    }
    const ordered_json base_metrics = read_json(baseline_dir / kMetricsFile);
    const ordered_json now_metrics = read_json(run_dir / kMetricsFile);

    // metrics.json, leaf by leaf: the baseline's order, then what the run added.
    const std::vector<MetricLeaf> base_leaves = metric_leaves(base_metrics);
    const std::vector<MetricLeaf> now_leaves = metric_leaves(now_metrics);
    std::map<std::string, const ordered_json*> base_by_path, now_by_path;
    for (const MetricLeaf& l : base_leaves) base_by_path[l.path] = &l.value;
    for (const MetricLeaf& l : now_leaves) now_by_path[l.path] = &l.value;
    for (const MetricLeaf& l : base_leaves) {
      const auto it = now_by_path.find(l.path);
      compare_value(scenario, l.path, &l.value, it == now_by_path.end() ? nullptr : it->second, tolerances, out);
    }
    for (const MetricLeaf& l : now_leaves)
      if (!base_by_path.contains(l.path)) compare_value(scenario, l.path, nullptr, &l.value, tolerances, out);

    // Every other file by its digest.
    const auto base_files = parse_digests(read_text(baseline_dir / kDigestsFile), (baseline_dir / kDigestsFile).string());
    const auto now_files = digest_run_files(run_dir);
    std::map<std::string, ordered_json> now_digest;
    for (const auto& [path, hex] : now_files) now_digest[path] = hex;
    std::map<std::string, bool> in_base;
    for (const auto& [path, hex] : base_files) {
      in_base[path] = true;
      const ordered_json b = hex;
      const auto it = now_digest.find(path);
      compare_value(scenario, "files/" + path, &b, it == now_digest.end() ? nullptr : &it->second, tolerances, out);
    }
    for (const auto& [path, hex] : now_files) {
      if (in_base.contains(path)) continue;
      const ordered_json n = hex;
      compare_value(scenario, "files/" + path, nullptr, &n, tolerances, out);
    }

    // Significance of moved means, from the per-movement (or per-subject) rows.
    std::optional<CsvTable> base_trials, now_trials;
    std::string trials_error;
    try {
      base_trials = parse_csv(read_text(baseline_dir / kTrialsFile), (baseline_dir / kTrialsFile).string());
      now_trials = parse_csv(read_text(run_dir / kTrialsFile), (run_dir / kTrialsFile).string());
    } catch (const std::exception& e) {
      base_trials.reset();
      now_trials.reset();
      trials_error = e.what();
    }
    compare_significance(scenario, base_metrics, now_metrics, base_trials, now_trials, trials_error, tolerances, out);
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  return out;
}

}  // namespace bcisim::run::regression
