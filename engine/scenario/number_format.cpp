#include "engine/scenario/number_format.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace bcisim::scenario {
namespace {

template <class T, class... Format>
std::string to_chars_string(T value, Format... format) {
  std::array<char, 400> buffer{};  // fixed notation of a double needs up to ~330 characters
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format...);
  return std::string(buffer.data(), result.ptr);
}

// Where fixed notation stays short and readable ("0.00062", "100000"); beyond, scientific.
constexpr double kFixedBelow = 1e16;
constexpr double kFixedFrom = 1e-4;

}  // namespace

std::string format_number(double value) {
  // The reader accepts finite numbers only, so these appear only in hand-made structs; spell them
  // the YAML way.
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  const double magnitude = std::fabs(value);
  if (magnitude == 0 || (magnitude >= kFixedFrom && magnitude < kFixedBelow)) {
    return to_chars_string(value, std::chars_format::fixed);
  }
  // Shortest round-trip digits, spelled so that YAML 1.1 readers (PyYAML) also see a float:
  // a '.' in the mantissa and a signed exponent ("1.0e-10", "6.2e-05").
  std::string text = to_chars_string(value, std::chars_format::scientific);
  const std::size_t exponent = text.find('e');
  if (text.find('.') == std::string::npos) text.insert(exponent, ".0");
  return text;
}

std::string format_number(std::int64_t value) { return to_chars_string(value); }

std::string format_number(std::uint64_t value) { return to_chars_string(value); }

}  // namespace bcisim::scenario
