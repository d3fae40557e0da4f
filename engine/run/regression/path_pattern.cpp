#include "engine/run/regression/path_pattern.hpp"

#include <algorithm>
#include <vector>

namespace bcisim::run::regression {
namespace {

bool is_separator(char c) { return c == '.' || c == '[' || c == ']'; }

bool glob(std::string_view pattern, std::string_view text, bool segments) {
  // Dynamic programming over (pattern position, text position): reachable[j] says whether
  // pattern[0, i) can match text[0, j). O(|pattern| |text|), no backtracking blow-up.
  const std::size_t n = text.size();
  std::vector<char> reachable(n + 1, 0), next(n + 1, 0);
  reachable[0] = 1;
  std::size_t i = 0;
  while (i < pattern.size()) {
    std::fill(next.begin(), next.end(), 0);
    if (pattern[i] == '*') {
      const bool any_segment = i + 1 < pattern.size() && pattern[i + 1] == '*';
      for (std::size_t j = 0; j <= n; ++j) {
        if (!reachable[j]) continue;
        next[j] = 1;
        for (std::size_t k = j; k < n && (any_segment || !segments || !is_separator(text[k])); ++k) next[k + 1] = 1;
      }
      i += any_segment ? 2 : 1;
    } else {
      for (std::size_t j = 0; j < n; ++j)
        if (reachable[j] && text[j] == pattern[i]) next[j + 1] = 1;
      ++i;
    }
    reachable.swap(next);
  }
  return reachable[n] != 0;
}

}  // namespace

bool matches_pattern(std::string_view pattern, std::string_view text) { return glob(pattern, text, true); }
bool matches_text_glob(std::string_view pattern, std::string_view text) { return glob(pattern, text, false); }

}  // namespace bcisim::run::regression
