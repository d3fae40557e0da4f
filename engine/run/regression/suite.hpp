#pragma once
// The regression suite: every *.yaml of a folder (scenarios/regression/) is one scenario, named
// by its file name without .yaml; its baseline is results/baselines/<name>/. Adding a scenario to
// the suite is adding one file (and `bcisim regress --update --only NAME --reason ...`).
#include <filesystem>
#include <string>
#include <vector>

namespace bcisim::run::regression {

struct SuiteEntry {
  std::string name;
  std::filesystem::path file;
};

// The suite's files sorted by name. Throws scenario::ScenarioError when the folder does not
// exist or holds no *.yaml.
std::vector<SuiteEntry> discover_suite(const std::filesystem::path& suite_dir);

}  // namespace bcisim::run::regression
