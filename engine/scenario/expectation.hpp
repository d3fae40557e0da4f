#pragma once
// The wording of "what a field accepts", shared by the reader's errors ("expected a number > 0
// (ohm)") and the documenter's "Allowed" column, so the two always agree.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

// "> 0", ">= 0", "<= 10", "in (0, 0.01]"; empty when unbounded.
std::string range_text(std::optional<double> min, bool min_exclusive, std::optional<double> max,
                       bool max_exclusive);
std::string range_text(std::optional<std::int64_t> min, std::optional<std::int64_t> max);
std::string range_text(std::optional<std::uint64_t> min, std::optional<std::uint64_t> max);

// "a number > 0 (ohm)".
std::string expect_number(const NumberSpec& spec);
// "an integer in [1, 1000000000]".
std::string expect_integer(const IntegerSpec<std::int64_t>& spec);
std::string expect_integer(const IntegerSpec<std::uint64_t>& spec);
// "a list of numbers >= 0 (s) with 1 to 4 elements".
std::string expect_number_list(const NumberListSpec& spec);
// "a list of names (one of Fz, Cz, ...)" / "one of Fz, Cz, ..." for one element.
std::string expect_string_list(const StringListSpec& spec);
std::string expect_string_element(const StringListSpec& spec);

}  // namespace bcisim::scenario
