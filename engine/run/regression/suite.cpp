#include "engine/run/regression/suite.hpp"

#include <algorithm>

#include "engine/scenario/scenario_error.hpp"

namespace bcisim::run::regression {
namespace fs = std::filesystem;

std::vector<SuiteEntry> discover_suite(const fs::path& suite_dir) {
  const scenario::Origin where{suite_dir.string(), 0, 0};
  std::error_code ec;
  if (!fs::is_directory(suite_dir, ec)) {
    throw scenario::ScenarioError::with_message(where, "", "the regression suite folder does not exist (expected a folder of scenario files)");
  }
  std::vector<SuiteEntry> suite;
  for (const fs::directory_entry& e : fs::directory_iterator(suite_dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    suite.push_back({e.path().stem().string(), e.path()});
  }
  if (suite.empty()) throw scenario::ScenarioError::with_message(where, "", "the regression suite folder holds no *.yaml scenario file");
  std::sort(suite.begin(), suite.end(), [](const SuiteEntry& a, const SuiteEntry& b) { return a.name < b.name; });
  return suite;
}

}  // namespace bcisim::run::regression
