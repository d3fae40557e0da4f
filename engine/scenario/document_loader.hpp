#pragma once
// Reads a scenario file into a Tree, following `extends` chains.

#include <filesystem>

#include "engine/scenario/tree.hpp"

namespace bcisim::scenario {

// Parses `file` (shown in messages as given). If its top-level mapping has `extends: other.yaml`,
// `other.yaml` (relative to `file`'s folder) is loaded first, recursively, and `file` is
// deep-merged over it; the `extends` key itself is removed from the result.
// Throws ScenarioError for: a file that cannot be read, malformed YAML, more than one YAML
// document, an empty document or a top level that is not a mapping, duplicate keys, a bad or
// missing `extends` target, and an `extends` cycle.
Tree load_document(const std::filesystem::path& file);

}  // namespace bcisim::scenario
