#include "engine/scenario/writer.hpp"

#include <string_view>

namespace bcisim::scenario {

std::string quote_yaml(std::string_view text) {
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"') {
      out += "\\\"";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;  // UTF-8 passes through unchanged
    }
  }
  return out + "\"";
}

std::string format_number_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += format_number(values[i]);
  }
  return out + "]";
}

std::string format_string_list(const std::vector<std::string>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += quote_yaml(values[i]);
  }
  return out + "]";
}

void Writer::line(std::string_view name, const std::string& text, std::string_view unit) {
  out_ += std::string(static_cast<std::size_t>(indent_), ' ');
  out_ += name;
  out_ += ": ";
  out_ += text;
  if (!unit.empty()) {
    out_ += "  # ";
    out_ += unit;
  }
  out_ += '\n';
}

}  // namespace bcisim::scenario
