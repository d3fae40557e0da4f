#pragma once
// Deterministic, round-tripping text for numbers (the resolved YAML must be byte-identical across
// runs and machines): std::to_chars shortest form, which reads back to the same double.

#include <cstdint>
#include <string>

namespace bcisim::scenario {

std::string format_number(double value);
std::string format_number(std::int64_t value);
std::string format_number(std::uint64_t value);

}  // namespace bcisim::scenario
