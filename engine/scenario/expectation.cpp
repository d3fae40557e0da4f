#include "engine/scenario/expectation.hpp"

#include "engine/scenario/number_format.hpp"

namespace bcisim::scenario {
namespace {

template <class T>
std::string range_of(std::optional<T> min, bool min_exclusive, std::optional<T> max,
                     bool max_exclusive) {
  if (min && max) {
    return "in " + std::string(min_exclusive ? "(" : "[") + format_number(*min) + ", " +
           format_number(*max) + (max_exclusive ? ")" : "]");
  }
  if (min) return (min_exclusive ? "> " : ">= ") + format_number(*min);
  if (max) return (max_exclusive ? "< " : "<= ") + format_number(*max);
  return {};
}

std::string with_range_and_unit(std::string text, const std::string& range,
                                std::string_view unit) {
  if (!range.empty()) text += " " + range;
  if (!unit.empty()) text += " (" + std::string(unit) + ")";
  return text;
}

}  // namespace

std::string range_text(std::optional<double> min, bool min_exclusive, std::optional<double> max,
                       bool max_exclusive) {
  return range_of(min, min_exclusive, max, max_exclusive);
}

std::string range_text(std::optional<std::int64_t> min, std::optional<std::int64_t> max) {
  return range_of(min, false, max, false);
}

std::string range_text(std::optional<std::uint64_t> min, std::optional<std::uint64_t> max) {
  return range_of(min, false, max, false);
}

std::string expect_number(const NumberSpec& spec) {
  return with_range_and_unit("a number",
                             range_text(spec.min, spec.min_exclusive, spec.max, spec.max_exclusive),
                             spec.unit);
}

std::string expect_integer(const IntegerSpec<std::int64_t>& spec) {
  return with_range_and_unit("an integer", range_text(spec.min, spec.max), spec.unit);
}

std::string expect_integer(const IntegerSpec<std::uint64_t>& spec) {
  // Unsigned: the lower bound 0 is implied by the type but worth saying.
  const std::optional<std::uint64_t> min = spec.min ? spec.min : std::optional<std::uint64_t>(0);
  return with_range_and_unit("an integer", range_text(min, spec.max), spec.unit);
}

std::string expect_number_list(const NumberListSpec& spec) {
  std::string text = with_range_and_unit(
      "a list of numbers", range_text(spec.min, spec.min_exclusive, spec.max, spec.max_exclusive),
      spec.unit);
  if (spec.max_size) {
    if (*spec.max_size == spec.min_size) {
      text += " with exactly " + std::to_string(spec.min_size) + " elements";
    } else {
      text += " with " + std::to_string(spec.min_size) + " to " + std::to_string(*spec.max_size) +
              " elements";
    }
  } else if (spec.min_size > 0) {
    text += " with at least " + std::to_string(spec.min_size) + " elements";
  }
  return text;
}

std::string expect_string_element(const StringListSpec& spec) {
  if (spec.choices.empty()) return "a string";
  std::string text = "one of ";
  for (std::size_t i = 0; i < spec.choices.size(); ++i) {
    if (i > 0) text += ", ";
    text += spec.choices[i];
  }
  return text;
}

std::string expect_string_list(const StringListSpec& spec) {
  std::string text = spec.unique ? "a list of distinct strings" : "a list of strings";
  if (spec.max_size) {
    if (*spec.max_size == spec.min_size) {
      text += " with exactly " + std::to_string(spec.min_size) + " elements";
    } else {
      text += " with " + std::to_string(spec.min_size) + " to " + std::to_string(*spec.max_size) + " elements";
    }
  } else if (spec.min_size > 0) {
    text += " with at least " + std::to_string(spec.min_size) + " elements";
  }
  if (!spec.choices.empty()) text += ", each " + expect_string_element(spec);
  return text;
}

}  // namespace bcisim::scenario
