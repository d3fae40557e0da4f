#include "engine/run/regression/tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/run/regression/path_pattern.hpp"
#include "engine/scenario/document_loader.hpp"
#include "engine/scenario/reader.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/suggestion.hpp"

namespace bcisim::run::regression {
namespace {

using scenario::ScenarioError;
using scenario::Tree;

void reject_unknown(const Tree& map, const std::vector<std::string>& allowed, const std::string& prefix) {
  for (const scenario::MapEntry& e : map.entries) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string message = "unknown key '" + e.key + "'";
    if (const auto match = scenario::closest_match(e.key, allowed)) {
      message += " (did you mean '" + *match + "'?)";
    } else {
      message += "; allowed here: ";
      for (std::size_t i = 0; i < allowed.size(); ++i) message += (i > 0 ? ", " : "") + allowed[i];
    }
    throw ScenarioError::with_message(e.key_origin, scenario::join_key_path(prefix, e.key), message);
  }
}

// The items of a top-level list, each checked to be a mapping.
std::vector<const Tree*> list_items(const Tree& root, const std::string& key, const std::string& what) {
  const scenario::MapEntry* entry = root.find(key);
  if (entry == nullptr || entry->value.kind == Tree::Kind::kNull) return {};
  if (entry->value.kind != Tree::Kind::kSequence) {
    throw ScenarioError(entry->value.origin, key, "a list of " + what, scenario::describe(entry->value));
  }
  std::vector<const Tree*> items;
  for (std::size_t i = 0; i < entry->value.items.size(); ++i) {
    const Tree& item = entry->value.items[i];
    if (item.kind != Tree::Kind::kMap) {
      throw ScenarioError(item.origin, key + "[" + std::to_string(i) + "]", what, scenario::describe(item));
    }
    items.push_back(&item);
  }
  return items;
}

void require_pattern(const std::string& pattern, const Tree& item, const std::string& prefix, const char* key) {
  if (!pattern.empty()) return;
  const scenario::MapEntry* e = item.find(key);
  throw ScenarioError(e != nullptr ? e->value.origin : item.origin, scenario::join_key_path(prefix, key), "a non-empty pattern", "an empty string");
}

}  // namespace

bool ToleranceRule::allows(double baseline, double now) const {
  if (!std::isfinite(baseline) || !std::isfinite(now)) return false;
  return std::fabs(now - baseline) <= std::max(absolute, relative * std::fabs(baseline));
}

bool RowFilter::keeps(std::string_view cell) const { return matches_text_glob(pattern, cell) != negate; }

const ToleranceRule* Tolerances::rule_for(std::string_view scenario_name, std::string_view path) const {
  for (const ToleranceRule& r : rules)
    if (matches_text_glob(r.scenario, scenario_name) && matches_pattern(r.metric, path)) return &r;
  return nullptr;
}

Tolerances load_tolerances(const std::filesystem::path& file) {
  const Tree root = scenario::load_document(file);
  reject_unknown(root, {"tolerances", "significance"}, "");
  Tolerances t;
  t.file = file.string();

  const auto rules = list_items(root, "tolerances", "rules (mappings with metric and absolute, relative or ignore)");
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const std::string prefix = "tolerances[" + std::to_string(i) + "]";
    ToleranceRule rule;
    scenario::Reader reader(rules[i], prefix, rules[i]->origin);
    reader.read(rule);
    require_pattern(rule.metric, *rules[i], prefix, "metric");
    require_pattern(rule.scenario, *rules[i], prefix, "scenario");
    if (rule.absolute == 0.0 && rule.relative == 0.0 && !rule.ignore) {
      throw ScenarioError::with_message(rules[i]->origin, prefix,
                                        "a rule needs absolute, relative or ignore: true (without them the value is compared exactly, "
                                        "as it is without a rule)");
    }
    rule.origin = rules[i]->origin;
    t.rules.push_back(std::move(rule));
  }

  const auto tests = list_items(root, "significance", "tests (mappings with metric and column)");
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const std::string prefix = "significance[" + std::to_string(i) + "]";
    // `where` (column -> glob) is a free mapping: read by hand, the rest by the schema reader.
    Tree fields = *tests[i];
    SignificanceRule rule;
    if (const scenario::MapEntry* where = fields.find("where"); where != nullptr) {
      const std::string where_path = prefix + ".where";
      if (where->value.kind != Tree::Kind::kMap && where->value.kind != Tree::Kind::kNull) {
        throw ScenarioError(where->value.origin, where_path, "a mapping of trials.csv column to a glob", scenario::describe(where->value));
      }
      for (const scenario::MapEntry& e : where->value.entries) {
        if (e.value.kind != Tree::Kind::kScalar) {
          throw ScenarioError(e.value.origin, scenario::join_key_path(where_path, e.key), "a glob on the column's cells (a string)",
                              scenario::describe(e.value));
        }
        RowFilter f;
        f.column = e.key;
        f.negate = e.value.scalar.starts_with('!');
        f.pattern = f.negate ? e.value.scalar.substr(1) : e.value.scalar;
        rule.where.push_back(std::move(f));
      }
      fields.erase("where");
    }
    scenario::Reader reader(&fields, prefix, tests[i]->origin);
    reader.read(rule);
    require_pattern(rule.metric, fields, prefix, "metric");
    require_pattern(rule.scenario, fields, prefix, "scenario");
    if (rule.column.empty()) require_pattern(rule.column, fields, prefix, "column");
    rule.origin = tests[i]->origin;
    t.significance.push_back(std::move(rule));
  }
  return t;
}

}  // namespace bcisim::run::regression
