#include "engine/scenario/scenario_error.hpp"

#include <utility>

namespace bcisim::scenario {

namespace {

std::string compose(const Origin& origin, const std::string& key_path, const std::string& message) {
  std::string text = to_string(origin) + ": ";
  if (!key_path.empty()) text += single_line(key_path) + ": ";  // a key may hold a newline
  return text + single_line(message);
}

}  // namespace

ScenarioError::ScenarioError(Origin origin, std::string key_path, std::string expected,
                             std::string found)
    : ScenarioError(Parts{std::move(origin), std::move(key_path), expected, found,
                          "expected " + expected + ", got " + found}) {}

ScenarioError ScenarioError::with_message(Origin origin, std::string key_path,
                                          std::string message) {
  return ScenarioError(Parts{std::move(origin), std::move(key_path), {}, {}, std::move(message)});
}

ScenarioError ScenarioError::combined(const std::vector<ScenarioError>& errors) {
  if (errors.size() == 1) return errors.front();
  std::string text;
  for (std::size_t i = 0; i < errors.size() && i < kMaxReported; ++i) {
    if (i > 0) text += "\n";
    text += errors[i].what();
  }
  if (errors.size() > kMaxReported) text += "\n... and " + std::to_string(errors.size() - kMaxReported) + " more errors";
  const ScenarioError& first = errors.front();
  ScenarioError e(Parts{first.origin_, first.key_path_, first.expected_, first.found_, first.message_});
  e.text_ = text;
  e.count_ = errors.size();
  e.errors_ = errors;
  return e;
}

const char* ScenarioError::what() const noexcept { return text_.empty() ? std::runtime_error::what() : text_.c_str(); }

ScenarioError::ScenarioError(Parts parts)
    : std::runtime_error(compose(parts.origin, parts.key_path, parts.message)),
      origin_(std::move(parts.origin)),
      key_path_(std::move(parts.key_path)),
      expected_(std::move(parts.expected)),
      found_(std::move(parts.found)),
      message_(std::move(parts.message)) {}

namespace {

std::string escaped(std::string_view text, std::size_t max_length) {
  std::string out;
  std::size_t shown = 0;
  for (const char c : text) {
    if (shown == max_length) {
      out += "...";
      break;
    }
    ++shown;
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c == '\r') out += "\\r";
    else if (byte < 0x20 || byte == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0x0f];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escaped(text, kMaxQuotedLength); }
std::string single_line(std::string_view text) { return escaped(text, std::string_view::npos); }

}  // namespace bcisim::scenario
