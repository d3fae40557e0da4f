#pragma once
// Glob patterns over metric paths and scenario names (results/baselines/tolerances.yaml):
//   *    any run of characters within one path segment (no '.', '[' or ']'),
//   **   any run of characters, segments included,
// everything else literal. "control.*.mean" matches control.ess_pct.mean but not
// per_subject[0].control.ess_pct.mean; "**.mean" matches both; "per_subject[*].control.**" every
// leaf of every subject's control block; "files/**" every output file's digest.
#include <string_view>

namespace bcisim::run::regression {

bool matches_pattern(std::string_view pattern, std::string_view text);

// A plain glob for text that has no segments (scenario names, trials.csv cells): '*' is any run
// of characters. "failed*" matches "failed: joint 2 reached its limit 2.35 rad".
bool matches_text_glob(std::string_view pattern, std::string_view text);

}  // namespace bcisim::run::regression
