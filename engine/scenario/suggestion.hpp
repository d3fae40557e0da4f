#pragma once
// "did you mean ...?" for unknown keys.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bcisim::scenario {

// Levenshtein distance (insertions, deletions, substitutions, each cost 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if it is close enough to be a plausible typo: at most 2 edits,
// or a third of the word's length for long words. Ties go to the earlier candidate.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

}  // namespace bcisim::scenario
