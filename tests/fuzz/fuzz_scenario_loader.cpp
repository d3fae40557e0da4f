// Fuzz harness: a scenario file (YAML text -> typed, validated Scenario), `extends:` included.
//
// The input is written as fuzzed.yaml beside copies of every shipped scenario, so that
// `extends: rakshit2020_plant.yaml` (or fuzzed.yaml itself, a cycle) resolves. Contract:
//   - load_scenario either returns a Scenario or throws scenario::ScenarioError;
//     nothing else escapes (no std::exception of another type, no crash, no sanitizer report);
//   - every error line starts with "<file>:<line>:<col>: " naming fuzzed.yaml or a shipped file;
//   - a returned Scenario is valid in the strong sense the CLI relies on: its resolved YAML
//     loads again, to the same resolved YAML (scenario.resolved.yaml reproduces the run);
//   - nothing is written to the folder.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>

#include "engine/scenario/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

namespace fs = std::filesystem;
using bcisim::fuzz::require;

struct Folder {
  fs::path dir;
  std::set<std::string> files;  // names of what the harness put there
  std::set<std::string> shown;  // how the loader shows them in messages
};

const Folder& folder() {
  static const Folder f = [] {
    Folder made;
    made.dir = bcisim::fuzz::scratch_dir("scenario");
    made.files = bcisim::fuzz::copy_shipped_scenarios(made.dir);
    made.files.insert("fuzzed.yaml");
    made.files.insert("resolved.yaml");
    for (const auto& name : made.files) made.shown.insert((made.dir / name).string());
    return made;
  }();
  return f;
}

void require_located(const bcisim::scenario::ScenarioError& e) {
  const std::string text = e.what();
  // A combined error has one located line per error; each must be located.
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = std::string_view(text).substr(start, end - start);
    if (!line.starts_with("... and "))
      require(bcisim::fuzz::starts_with_location(line, folder().shown), "every error line is file:line:col: ...",
              std::string(line));
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Folder& f = folder();
  const fs::path fuzzed = f.dir / "fuzzed.yaml";
  const fs::path resolved_file = f.dir / "resolved.yaml";
  bcisim::fuzz::write_bytes(fuzzed, std::string_view(reinterpret_cast<const char*>(data), size));
  bcisim::fuzz::write_bytes(resolved_file, "");
  try {
    const bcisim::scenario::Scenario scenario = bcisim::scenario::load_scenario(fuzzed);
    const std::string resolved = bcisim::scenario::resolved_yaml(scenario);
    bcisim::fuzz::write_bytes(resolved_file, resolved);
    std::string again;
    try {
      again = bcisim::scenario::resolved_yaml(bcisim::scenario::load_scenario(resolved_file));
    } catch (const bcisim::scenario::ScenarioError& e) {
      bcisim::fuzz::violated("the resolved YAML of a loaded scenario loads again", e.what());
    }
    require(again == resolved, "the resolved YAML loads to the same resolved YAML", resolved);
  } catch (const bcisim::scenario::ScenarioError& e) {
    require_located(e);
  } catch (const std::exception& e) {
    bcisim::fuzz::violated("only ScenarioError escapes the loader", e.what());
  }
  bcisim::fuzz::require_nothing_written(f.dir, f.files);
  return 0;
}
