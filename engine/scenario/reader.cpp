#include "engine/scenario/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "engine/scenario/expectation.hpp"
#include "engine/scenario/suggestion.hpp"

namespace bcisim::scenario {
namespace {

// Numbers and booleans are plain scalars; a quoted "1.0" is a string, as in YAML itself.
bool plain_text(const Tree& node, std::string_view& text) {
  if (node.kind != Tree::Kind::kScalar || node.quoted) return false;
  text = node.scalar;
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);  // from_chars rejects '+'
  return !text.empty();
}

bool parse_double(const Tree& node, double& out) {
  std::string_view text;
  if (!plain_text(node, text)) return false;
  double value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc{} || result.ptr != text.data() + text.size()) return false;
  // Infinity and NaN are never meaningful configuration values here.
  if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

// Accepts integer syntax, and also an exactly integral number such as 1e6 (convenient for
// step counts). Out-of-range values fail.
template <class Int>
bool parse_integer(const Tree& node, Int& out) {
  std::string_view text;
  if (!plain_text(node, text)) return false;
  Int value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec == std::errc{} && result.ptr == text.data() + text.size()) {
    out = value;
    return true;
  }
  double real = 0;
  if (!parse_double(node, real) || std::trunc(real) != real) return false;
  // 2^63 and 2^64 are exact doubles; the half-open bounds keep the cast defined.
  const double lower = static_cast<double>(std::numeric_limits<Int>::min());
  const double upper = std::is_signed_v<Int> ? 9223372036854775808.0 : 18446744073709551616.0;
  if (real < lower || real >= upper) return false;
  out = static_cast<Int>(real);
  return true;
}

bool in_range(double value, std::optional<double> min, bool min_exclusive,
              std::optional<double> max, bool max_exclusive) {
  if (min && (min_exclusive ? !(value > *min) : !(value >= *min))) return false;
  if (max && (max_exclusive ? !(value < *max) : !(value <= *max))) return false;
  return true;
}

template <class Int>
void read_integer(const Tree* node, const std::string& key_path, Int& value,
                  const IntegerSpec<Int>& spec, const std::string& expected) {
  Int parsed = 0;
  if (!parse_integer(*node, parsed) || (spec.min && parsed < *spec.min) ||
      (spec.max && parsed > *spec.max)) {
    throw ScenarioError(node->origin, key_path, expected, describe(*node));
  }
  value = parsed;
}

// Relative paths in a file are relative to that file; those from --set to the working folder.
std::filesystem::path base_folder(const Origin& origin) {
  if (origin.file.starts_with("--set[")) return {};
  return std::filesystem::path(origin.file).parent_path();
}

}  // namespace

Reader::Reader(const Tree* map, std::string prefix, Origin where, std::vector<ScenarioError>* errors)
    : map_(map), prefix_(std::move(prefix)), where_(std::move(where)), errors_(errors) {}

std::string Reader::key_path(std::string_view name) const { return join_key_path(prefix_, name); }

Origin Reader::where_for(std::string_view name) const {
  if (map_ != nullptr) {
    if (const MapEntry* entry = map_->find(name)) return entry->value.origin;
  }
  return where_;
}

const Tree* Reader::field(std::string_view name, bool required, const std::string& expected) const {
  const MapEntry* entry = map_ != nullptr ? map_->find(name) : nullptr;
  if (entry != nullptr) return &entry->value;
  // A misspelt required key was already reported as unknown (with its did-you-mean): saying
  // that it is also missing would be the same error twice.
  if (required && !unknown_key_here_) {
    throw ScenarioError::with_message(where_, key_path(name),
                                      "missing required key '" + std::string(name) +
                                          "' (expected " + expected + ")");
  }
  return nullptr;
}

const Tree* Reader::section_node(std::string_view name) const {
  const MapEntry* entry = map_ != nullptr ? map_->find(name) : nullptr;
  if (entry == nullptr || entry->value.kind == Tree::Kind::kNull) return nullptr;
  if (entry->value.kind != Tree::Kind::kMap) {
    throw ScenarioError(entry->value.origin, key_path(name), "a mapping (a section of keys)",
                        describe(entry->value));
  }
  return &entry->value;
}

void Reader::reject_unknown_keys(const std::vector<std::string>& allowed) {
  if (map_ == nullptr) return;
  for (const MapEntry& entry : map_->entries) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) == allowed.end()) unknown_key_here_ = true;
    guard([&] { reject_if_unknown(entry, allowed); });
  }
}

void Reader::reject_if_unknown(const MapEntry& entry, const std::vector<std::string>& allowed) const {
  {
    bool known = false;
    for (const std::string& name : allowed) known = known || name == entry.key;
    if (known) return;
    std::string message = "unknown key '" + printable(entry.key) + "'";
    if (std::optional<std::string> match = closest_match(entry.key, allowed)) {
      message += " (did you mean '" + *match + "'?)";
    } else {
      message += "; allowed here: ";
      for (std::size_t i = 0; i < allowed.size(); ++i) {
        message += (i > 0 ? ", " : "") + allowed[i];
      }
    }
    throw ScenarioError::with_message(entry.key_origin, key_path(entry.key), message);
  }
}

std::string Reader::describe_with_suggestion(const Tree& node, const std::vector<std::string>& choices) {
  std::string text = describe(node);
  if (node.kind == Tree::Kind::kScalar) {
    if (const std::optional<std::string> match = closest_match(node.scalar, choices)) text += " (did you mean '" + *match + "'?)";
  }
  return text;
}

std::string Reader::one_of(const std::vector<std::string>& names) {
  std::string text = "one of ";
  for (std::size_t i = 0; i < names.size(); ++i) text += (i > 0 ? ", " : "") + names[i];
  return text;
}

void Reader::number_impl(std::string_view name, double& value, const NumberSpec& spec) {
  const std::string expected = expect_number(spec);
  const Tree* node = field(name, spec.required, expected);
  if (node == nullptr) return;
  double parsed = 0;
  if (!parse_double(*node, parsed) ||
      !in_range(parsed, spec.min, spec.min_exclusive, spec.max, spec.max_exclusive)) {
    throw ScenarioError(node->origin, key_path(name), expected, describe(*node));
  }
  value = parsed;
}

void Reader::integer_impl(std::string_view name, std::int64_t& value,
                     const IntegerSpec<std::int64_t>& spec) {
  const std::string expected = expect_integer(spec);
  const Tree* node = field(name, spec.required, expected);
  if (node != nullptr) read_integer(node, key_path(name), value, spec, expected);
}

void Reader::integer_impl(std::string_view name, std::uint64_t& value,
                     const IntegerSpec<std::uint64_t>& spec) {
  const std::string expected = expect_integer(spec);
  const Tree* node = field(name, spec.required, expected);
  if (node != nullptr) read_integer(node, key_path(name), value, spec, expected);
}

void Reader::boolean_impl(std::string_view name, bool& value, const BoolSpec& spec) {
  const std::string expected = "a boolean (true or false)";
  const Tree* node = field(name, spec.required, expected);
  if (node == nullptr) return;
  std::string_view text;
  if (plain_text(*node, text)) {
    if (text == "true" || text == "True" || text == "TRUE") {
      value = true;
      return;
    }
    if (text == "false" || text == "False" || text == "FALSE") {
      value = false;
      return;
    }
  }
  throw ScenarioError(node->origin, key_path(name), expected, describe(*node));
}

void Reader::string_impl(std::string_view name, std::string& value, const StringSpec& spec) {
  const Tree* node = field(name, spec.required, "a string");
  if (node == nullptr) return;
  if (node->kind != Tree::Kind::kScalar) {
    throw ScenarioError(node->origin, key_path(name), "a string", describe(*node));
  }
  if (!spec.choices.empty()) {
    bool known = false;
    for (std::string_view choice : spec.choices) known = known || choice == node->scalar;
    if (!known) {
      std::string expected = "one of ";
      for (std::size_t i = 0; i < spec.choices.size(); ++i) expected += std::string(i > 0 ? ", " : "") + std::string(spec.choices[i]);
      const std::vector<std::string> choices(spec.choices.begin(), spec.choices.end());
      throw ScenarioError(node->origin, key_path(name), expected, describe_with_suggestion(*node, choices));
    }
  }
  value = node->scalar;
}

void Reader::path_impl(std::string_view name, std::filesystem::path& value, const PathSpec& spec) {
  const std::string expected = "the path of an existing file (relative to the scenario file)";
  const Tree* node = field(name, spec.required, expected);
  if (node == nullptr) return;
  if (node->kind != Tree::Kind::kScalar || node->scalar.empty()) {
    throw ScenarioError(node->origin, key_path(name), expected, describe(*node));
  }
  const std::filesystem::path shown = (base_folder(node->origin) / node->scalar).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(shown, error)) {
    throw ScenarioError(node->origin, key_path(name), expected,
                        "\"" + node->scalar + "\" (" + shown.generic_string() + ": no such file)");
  }
  // Absolute, so the resolved YAML written into an output folder still names the same file.
  value = std::filesystem::absolute(shown, error).lexically_normal();
  if (error) value = shown;
}

const Tree* Reader::list_field(std::string_view name, bool required, const std::string& expected, std::size_t min_size,
                               std::optional<std::size_t> max_size) const {
  const Tree* node = field(name, required, expected);
  if (node == nullptr) return nullptr;
  if (node->kind != Tree::Kind::kSequence || node->items.size() < min_size || (max_size && node->items.size() > *max_size)) {
    const std::string found = node->kind == Tree::Kind::kSequence
                                  ? "a list of " + std::to_string(node->items.size()) + " elements"
                                  : describe(*node);
    throw ScenarioError(node->origin, key_path(name), expected, found);
  }
  return node;
}

void Reader::number_list_impl(std::string_view name, std::vector<double>& value,
                         const NumberListSpec& spec) {
  const std::string expected = expect_number_list(spec);
  const Tree* node = list_field(name, spec.required, expected, spec.min_size, spec.max_size);
  if (node == nullptr) return;
  const NumberSpec element{.unit = spec.unit,
                           .min = spec.min,
                           .min_exclusive = spec.min_exclusive,
                           .max = spec.max,
                           .max_exclusive = spec.max_exclusive};
  std::vector<double> parsed;
  for (std::size_t i = 0; i < node->items.size(); ++i) {
    const Tree& item = node->items[i];
    double number = 0;
    if (!parse_double(item, number) ||
        !in_range(number, spec.min, spec.min_exclusive, spec.max, spec.max_exclusive)) {
      throw ScenarioError(item.origin, key_path(name) + "[" + std::to_string(i) + "]",
                          expect_number(element), describe(item));
    }
    parsed.push_back(number);
  }
  value = std::move(parsed);
}

void Reader::string_list_impl(std::string_view name, std::vector<std::string>& value,
                         const StringListSpec& spec) {
  const std::string expected = expect_string_list(spec);
  const Tree* node = list_field(name, spec.required, expected, spec.min_size, spec.max_size);
  if (node == nullptr) return;
  std::vector<std::string> parsed;
  for (std::size_t i = 0; i < node->items.size(); ++i) {
    const Tree& item = node->items[i];
    const std::string item_path = key_path(name) + "[" + std::to_string(i) + "]";
    if (item.kind != Tree::Kind::kScalar) {
      throw ScenarioError(item.origin, item_path, expect_string_element(spec), describe(item));
    }
    if (!spec.choices.empty()) {
      bool known = false;
      for (std::string_view choice : spec.choices) known = known || choice == item.scalar;
      if (!known) {
        const std::vector<std::string> choices(spec.choices.begin(), spec.choices.end());
        throw ScenarioError(item.origin, item_path, expect_string_element(spec), describe_with_suggestion(item, choices));
      }
    }
    if (spec.unique) {
      for (std::size_t j = 0; j < parsed.size(); ++j) {
        if (parsed[j] == item.scalar) {
          throw ScenarioError(item.origin, item_path, "no element twice (it is element " + std::to_string(j) + " too)",
                              describe(item));
        }
      }
    }
    parsed.push_back(item.scalar);
  }
  value = std::move(parsed);
}

}  // namespace bcisim::scenario
