#pragma once
// The one error type of scenario loading. The CLI prints what() (a single line) and exits 2.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/origin.hpp"

namespace bcisim::scenario {

class ScenarioError : public std::runtime_error {
 public:
  // what() = "file:line:col: key.path: expected <expected>, got <found>".
  ScenarioError(Origin origin, std::string key_path, std::string expected, std::string found);

  // For errors that are not a type/range mismatch (unknown key, duplicate key, cycle, malformed
  // YAML): what() = "file:line:col: key.path: <message>" (the key path is left out when empty).
  static ScenarioError with_message(Origin origin, std::string key_path, std::string message);

  // Several independent errors of one file, as compilers report them: what() is one line per
  // error (at most kMaxReported, then "... and N more errors"); origin() and key_path() are the
  // first error's. `errors` must not be empty.
  static ScenarioError combined(const std::vector<ScenarioError>& errors);
  static constexpr std::size_t kMaxReported = 20;
  std::size_t count() const { return count_; }  // errors it stands for (1 unless combined)
  // The errors a combined() error stands for, in order (all of them, also those past
  // kMaxReported); empty for a single error.
  const std::vector<ScenarioError>& errors() const { return errors_; }
  const char* what() const noexcept override;

  const Origin& origin() const { return origin_; }
  const std::string& key_path() const { return key_path_; }
  // Empty for errors made with with_message().
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }
  // The part after the key path.
  const std::string& message() const { return message_; }

 private:
  struct Parts {
    Origin origin;
    std::string key_path;
    std::string expected;
    std::string found;
    std::string message;
  };
  explicit ScenarioError(Parts parts);

  Origin origin_;
  std::size_t count_ = 1;
  std::vector<ScenarioError> errors_;  // combined(): the parts
  std::string text_;  // combined(): every error's line
  std::string key_path_;
  std::string expected_;
  std::string found_;
  std::string message_;
};

// Text from the input as it may appear inside a one-line message: a control character (a newline
// of a multi-line YAML string, a NUL) written as \n, \t or \xHH, and text longer than
// kMaxQuotedLength cut with "...". Every error is one line per error (fuzzed contract,
// tests/fuzz), whatever the input held.
inline constexpr std::size_t kMaxQuotedLength = 200;
std::string printable(std::string_view text);
// The same escapes without the cut: every error's whole message passes through it, so that a
// value quoted from the input by any message (an extends path, a file name) keeps it one line.
std::string single_line(std::string_view text);

}  // namespace bcisim::scenario
