#pragma once
// The public entry points for scenario files (used by engine/cli and engine/run).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/scenario/scenario_config.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario {

// Loads and validates a scenario file: follows `extends`, applies `--set key.path=value`
// options (the text after --set, in command-line order), fills in defaults.
// Throws ScenarioError; its what() is the one-line message the CLI prints before exiting 2.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& set_overrides = {});

// The scenario as YAML with every key (defaults filled in), in schema order; byte-deterministic,
// and loading it again gives an equal Scenario. Written as scenario.resolved.yaml.
std::string resolved_yaml(const Scenario& scenario);

// The markdown key tables of scenarios/README.md (between its GENERATED KEYS markers).
std::string schema_markdown();

}  // namespace bcisim::scenario
