#pragma once
// Command-line overrides: `--set key.path=value`.
//
// Location convention: the N-th --set option (1-based, in command-line order) is reported as the
// file "--set[N]", line 1, and the column (1-based) within its "key=value" text where the
// offending part starts: the first character of the offending key segment, or the first character
// after '=' for the value (plus the offset inside the value, for an element of a list). So
// `--set plant.motr.x=1` gives "--set[1]:1:7: plant.motr: unknown key 'motr' ...".

#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/tree.hpp"

namespace bcisim::scenario {

struct Override {
  struct Segment {
    std::string key;
    int column = 0;  // 1-based column of the segment in the option text
  };
  std::vector<Segment> path;
  Tree value;  // parsed as YAML, so `1e-3`, `true`, `[1, 2]` and `"text"` work
};

// Parses the `index`-th (1-based) option text "key.path=value". Throws ScenarioError for a
// missing '=', an empty key or an empty path segment, and a value that is not valid YAML.
Override parse_override(std::string_view text, int index);

// Sets the value at the override's path in `tree` (a mapping), creating intermediate mappings
// where missing and replacing non-mapping values on the way. The new nodes carry the --set
// origin, so typed reading reports errors (unknown key, wrong type, out of range) at the option.
void apply_override(Tree& tree, const Override& override_value);

// parse_override + apply_override for each option, in order (a later option wins).
void apply_overrides(Tree& tree, const std::vector<std::string>& options);

}  // namespace bcisim::scenario
