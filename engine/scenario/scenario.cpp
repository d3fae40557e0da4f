#include "engine/scenario/scenario.hpp"

#include "engine/scenario/documenter.hpp"
#include "engine/scenario/load_config.hpp"
#include "engine/scenario/writer.hpp"

namespace bcisim::scenario {

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& set_overrides) {
  return load_config<Scenario>(file, set_overrides);
}

std::string resolved_yaml(const Scenario& scenario) {
  return "# Resolved scenario: every key, defaults filled in (bcisim).\n" + write_config(scenario);
}

std::string schema_markdown() { return document_config<Scenario>(); }

}  // namespace bcisim::scenario
