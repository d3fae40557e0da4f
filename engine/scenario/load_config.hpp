#pragma once
// File + overrides -> typed configuration, for any root struct with a visit_fields schema
// (Scenario, and test-only structs).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/scenario/document_loader.hpp"
#include "engine/scenario/overrides.hpp"
#include "engine/scenario/reader.hpp"

namespace bcisim::scenario {

// Loads `file` (following `extends`), applies the --set options in order, then reads and
// validates. Throws ScenarioError.
template <class Config>
Config load_config(const std::filesystem::path& file,
                   const std::vector<std::string>& set_overrides = {}) {
  Tree tree = load_document(file);
  apply_overrides(tree, set_overrides);
  return read_config<Config>(tree);
}

}  // namespace bcisim::scenario
