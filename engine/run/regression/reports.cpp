#include "engine/run/regression/reports.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "engine/run/text_format.hpp"

namespace bcisim::run::regression {
namespace {

using nlohmann::ordered_json;

std::string number_text(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string short_string(const std::string& s) {
  const bool digest = s.size() == 64 && s.find_first_not_of("0123456789abcdef") == std::string::npos;
  if (digest) return s.substr(0, 12);
  if (s.size() > 40) return "\"" + s.substr(0, 37) + "...\"";
  return "\"" + s + "\"";
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') out += ' ';
        else out += c;
    }
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// Pads to a width (columns of the stdout table).
std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

std::string verdict_text(const ValueComparison& v) {
  std::string t = to_string(v.verdict);
  if (v.verdict == Verdict::kWithinTolerance || v.verdict == Verdict::kIgnored) {
    if (v.rule != nullptr) t += " (" + scenario::to_string(v.rule->origin) + ")";
  }
  if (!v.note.empty()) t += "; " + v.note;
  return t;
}

std::string value_or_dash(const std::optional<ordered_json>& v, const std::optional<ordered_json>& other) {
  if (!v) return "-";
  return display_value(*v, other ? &*other : nullptr);
}

// Rows of moved values printed per scenario (the reports hold all of them).
constexpr std::size_t kShownRowsPerScenario = 40;

std::string scenario_summary(const ScenarioComparison& s) {
  if (s.missing_baseline) return "NO BASELINE: " + s.failure;
  if (!s.failure.empty()) return "FAILED: " + s.failure;
  std::string t = count_of(s.values.size(), "value", "values") + ": " + std::to_string(s.count(Verdict::kEqual)) + " equal";
  for (const Verdict v : {Verdict::kWithinTolerance, Verdict::kIgnored, Verdict::kChanged, Verdict::kAdded, Verdict::kRemoved}) {
    if (const std::size_t n = s.count(v); n > 0) t += ", " + std::to_string(n) + " " + to_string(v);
  }
  if (!s.significance.empty()) t += "; " + std::to_string(s.significance.size()) + " significance tests";
  t += s.regressed() ? " -> REGRESSED (" + std::to_string(s.regressions()) + ")" : " -> ok";
  return t;
}

}  // namespace

bool SuiteReport::regressed() const {
  return std::any_of(scenarios.begin(), scenarios.end(), [](const ScenarioComparison& s) { return s.regressed(); });
}

std::string display_value(const ordered_json& value, const ordered_json* other) {
  if (value.is_number()) {
    const double v = value.get<double>();
    std::string text = number_text(v, 6);
    if (other != nullptr && other->is_number() && other->get<double>() != v && number_text(other->get<double>(), 6) == text) {
      text = number_text(v, 17);  // 6 digits would show two different numbers alike
    }
    return text;
  }
  if (value.is_string()) return short_string(value.get<std::string>());
  if (value.is_null()) return "null";
  return value.dump();
}

std::string display_change(const ValueComparison& v) {
  if (!v.baseline || !v.now || !v.baseline->is_number() || !v.now->is_number()) return {};
  const double b = v.baseline->get<double>(), n = v.now->get<double>();
  const double d = n - b;
  if (d == 0.0) return {};
  std::string t = (d > 0 ? "+" : "") + number_text(d, 3);
  if (b != 0.0) t += " (" + std::string(d > 0 ? "+" : "") + number_text(100.0 * d / std::fabs(b), 3) + " %)";
  return t;
}

std::string display_noise(const SignificanceComparison& s) {
  if (s.verdict == NoiseVerdict::kNotTestable) return "not testable: " + s.note;
  const std::string p = s.p_value < 0.001 ? "p < 0.001" : "p = " + number_text(s.p_value, 2);
  return std::string(to_string(s.verdict)) + " (" + p + ", n " + std::to_string(s.n_baseline) + " -> " + std::to_string(s.n_now) + ")";
}

std::string text_report(const SuiteReport& r, bool all) {
  std::string out;
  std::size_t w_metric = 6, w_base = 8, w_now = 3, w_change = 6;
  for (const ScenarioComparison& s : r.scenarios) {
    for (const ValueComparison& v : s.values) {
      if (v.verdict == Verdict::kEqual && !all) continue;
      w_metric = std::max(w_metric, v.path.size());
      w_base = std::max(w_base, value_or_dash(v.baseline, v.now).size());
      w_now = std::max(w_now, value_or_dash(v.now, v.baseline).size());
      w_change = std::max(w_change, display_change(v).size());
    }
    for (const SignificanceComparison& g : s.significance) {
      const ordered_json b = g.baseline_value, n = g.now_value;
      w_metric = std::max(w_metric, g.metric.size());
      w_base = std::max(w_base, display_value(b, &n).size());
      w_now = std::max(w_now, display_value(n, &b).size());
    }
  }
  w_metric = std::min<std::size_t>(w_metric, 60);
  for (std::size_t i = 0; i < r.scenarios.size(); ++i) {
    const ScenarioComparison& s = r.scenarios[i];
    out += s.scenario + ": " + scenario_summary(s);
    if (i < r.wall_s.size()) out += " [" + format_double("%.1f", r.wall_s[i]) + " s]";
    out += "\n";
    bool header = false;
    std::size_t shown = 0, hidden = 0;
    for (const ValueComparison& v : s.values) {
      if (v.verdict == Verdict::kEqual && !all) continue;
      if (!all && shown == kShownRowsPerScenario) {
        ++hidden;
        continue;
      }
      ++shown;
      if (!header) {
        out += "  " + pad("metric", w_metric) + "  " + pad("baseline", w_base) + "  " + pad("now", w_now) + "  " + pad("change", w_change) +
               "  verdict\n";
        header = true;
      }
      out += "  " + pad(v.path, w_metric) + "  " + pad(value_or_dash(v.baseline, v.now), w_base) + "  " + pad(value_or_dash(v.now, v.baseline), w_now) +
             "  " + pad(display_change(v), w_change) + "  " + verdict_text(v) + "\n";
    }
    if (hidden > 0) out += "  (" + std::to_string(hidden) + " more moved values in report.md and regress.json; --all lists them here)\n";
    if (!s.significance.empty()) {
      out += "  " + pad("mean (significance, Welch)", w_metric) + "  " + pad("baseline", w_base) + "  " + pad("now", w_now) + "  noise\n";
      for (const SignificanceComparison& g : s.significance) {
        const ordered_json b = g.baseline_value, n = g.now_value;
        out += "  " + pad(g.metric, w_metric) + "  " + pad(display_value(b, &n), w_base) + "  " + pad(display_value(n, &b), w_now) + "  " +
               display_noise(g) + "\n";
      }
    }
  }
  std::size_t regressed = 0;
  for (const ScenarioComparison& s : r.scenarios) regressed += s.regressed() ? 1 : 0;
  out += "regress: " + count_of(r.scenarios.size(), "scenario", "scenarios") + ", " + std::to_string(regressed) + " regressed";
  if (!r.wall_s.empty()) out += ", " + format_double("%.1f", std::accumulate(r.wall_s.begin(), r.wall_s.end(), 0.0)) + " s of runs";
  out += "\n";
  return out;
}

std::string markdown_report(const SuiteReport& r) {
  std::string out = "# bcisim regress\n\n";
  out += "Suite `" + r.suite_dir + "` against `" + r.baselines_dir + "`";
  out += r.tolerances_file.empty() ? " (no tolerance file: every value exact)" : " with `" + r.tolerances_file + "`";
  if (!r.set_overrides.empty()) {
    out += "; overrides:";
    for (const std::string& s : r.set_overrides) out += " `--set " + s + "`";
  }
  out += ".\n\n";
  out += r.regressed() ? "**Regressed.**\n\n" : "**No regression.**\n\n";
  out += "| scenario | result | values | equal | moved | significance tests | wall s |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.scenarios.size(); ++i) {
    const ScenarioComparison& s = r.scenarios[i];
    const std::size_t moved = s.values.size() - s.count(Verdict::kEqual);
    out += "| " + md_cell(s.scenario) + " | " + (s.failure.empty() ? (s.regressed() ? "REGRESSED" : "ok") : md_cell((s.missing_baseline ? "NO BASELINE: " : "FAILED: ") + s.failure)) + " | " +
           std::to_string(s.values.size()) + " | " + std::to_string(s.count(Verdict::kEqual)) + " | " + std::to_string(moved) + " | " +
           std::to_string(s.significance.size()) + " | " + (i < r.wall_s.size() ? format_double("%.1f", r.wall_s[i]) : std::string()) + " |\n";
  }
  for (const ScenarioComparison& s : r.scenarios) {
    const bool moved = s.values.size() != s.count(Verdict::kEqual);
    if (!moved && s.significance.empty()) continue;
    out += "\n## " + s.scenario + "\n\n";
    if (moved) {
      out += "| metric | baseline | now | change | verdict |\n|---|---|---|---|---|\n";
      for (const ValueComparison& v : s.values) {
        if (v.verdict == Verdict::kEqual) continue;
        out += "| `" + md_cell(v.path) + "` | " + md_cell(value_or_dash(v.baseline, v.now)) + " | " + md_cell(value_or_dash(v.now, v.baseline)) + " | " +
               md_cell(display_change(v)) + " | " + (v.regression ? "**" + md_cell(verdict_text(v)) + "**" : md_cell(verdict_text(v))) + " |\n";
      }
      out += "\n";
    }
    if (!s.significance.empty()) {
      out += "| mean | baseline | now | noise (Welch's t-test on trials.csv) |\n|---|---|---|---|\n";
      for (const SignificanceComparison& g : s.significance) {
        const ordered_json b = g.baseline_value, n = g.now_value;
        out += "| `" + md_cell(g.metric) + "` | " + display_value(b, &n) + " | " + display_value(n, &b) + " | " + md_cell(display_noise(g)) + " |\n";
      }
    }
  }
  return out;
}

std::string junit_report(const SuiteReport& r) {
  std::size_t failures = 0;
  double total_s = 0.0;
  for (const ScenarioComparison& s : r.scenarios) failures += s.regressed() ? 1 : 0;
  for (double w : r.wall_s) total_s += w;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<testsuites name=\"bcisim regress\" tests=\"" + std::to_string(r.scenarios.size()) + "\" failures=\"" + std::to_string(failures) +
         "\" time=\"" + format_double("%.3f", total_s) + "\">\n";
  out += "  <testsuite name=\"" + xml_escape(r.suite_dir) + "\" tests=\"" + std::to_string(r.scenarios.size()) + "\" failures=\"" +
         std::to_string(failures) + "\" errors=\"0\" time=\"" + format_double("%.3f", total_s) + "\">\n";
  for (std::size_t i = 0; i < r.scenarios.size(); ++i) {
    const ScenarioComparison& s = r.scenarios[i];
    out += "    <testcase classname=\"regression\" name=\"" + xml_escape(s.scenario) + "\" time=\"" +
           format_double("%.3f", i < r.wall_s.size() ? r.wall_s[i] : 0.0) + "\">\n";
    if (!s.failure.empty()) {
      out += "      <failure message=\"" + xml_escape(s.failure) + "\" type=\"run\"/>\n";
    }
    for (const ValueComparison& v : s.values) {
      if (!v.regression) continue;
      const std::string message = v.path + ": " + value_or_dash(v.baseline, v.now) + " -> " + value_or_dash(v.now, v.baseline) + " (" + to_string(v.verdict) +
                                  (display_change(v).empty() ? "" : ", " + display_change(v)) + ")";
      std::string detail;
      for (const SignificanceComparison& g : s.significance)
        if (g.metric == v.path) detail = display_noise(g);
      out += "      <failure message=\"" + xml_escape(message) + "\" type=\"" + to_string(v.verdict) + "\">" + xml_escape(detail) + "</failure>\n";
    }
    std::string system_out = scenario_summary(s) + "\n";
    for (const SignificanceComparison& g : s.significance) system_out += g.metric + ": " + display_noise(g) + "\n";
    out += "      <system-out>" + xml_escape(system_out) + "</system-out>\n";
    out += "    </testcase>\n";
  }
  out += "  </testsuite>\n</testsuites>\n";
  return out;
}

std::string json_report(const SuiteReport& r) {
  ordered_json j;
  j["suite"] = r.suite_dir;
  j["baselines"] = r.baselines_dir;
  j["tolerances"] = r.tolerances_file.empty() ? ordered_json(nullptr) : ordered_json(r.tolerances_file);
  j["set"] = r.set_overrides;
  j["regressed"] = r.regressed();
  ordered_json scenarios = ordered_json::array();
  for (const ScenarioComparison& s : r.scenarios) {
    ordered_json js;
    js["scenario"] = s.scenario;
    js["regressed"] = s.regressed();
    js["failure"] = s.failure.empty() ? ordered_json(nullptr) : ordered_json(s.failure);
    ordered_json values = ordered_json::array();
    for (const ValueComparison& v : s.values) {
      ordered_json jv;
      jv["path"] = v.path;
      jv["baseline"] = v.baseline ? *v.baseline : ordered_json(nullptr);
      jv["now"] = v.now ? *v.now : ordered_json(nullptr);
      jv["verdict"] = to_string(v.verdict);
      jv["regression"] = v.regression;
      if (v.rule != nullptr) jv["rule"] = scenario::to_string(v.rule->origin);
      if (!v.note.empty()) jv["note"] = v.note;
      values.push_back(std::move(jv));
    }
    js["values"] = std::move(values);
    ordered_json tests = ordered_json::array();
    for (const SignificanceComparison& g : s.significance) {
      ordered_json jg;
      jg["metric"] = g.metric;
      jg["baseline"] = g.baseline_value;
      jg["now"] = g.now_value;
      jg["n_baseline"] = g.n_baseline;
      jg["n_now"] = g.n_now;
      jg["p_value"] = g.verdict == NoiseVerdict::kNotTestable ? ordered_json(nullptr) : ordered_json(g.p_value);
      jg["verdict"] = to_string(g.verdict);
      if (!g.note.empty()) jg["note"] = g.note;
      jg["rule"] = scenario::to_string(g.rule->origin);
      tests.push_back(std::move(jg));
    }
    js["significance"] = std::move(tests);
    scenarios.push_back(std::move(js));
  }
  j["scenarios"] = std::move(scenarios);
  return j.dump(2) + "\n";
}

}  // namespace bcisim::run::regression
