// Fuzz harness: the command-line option parsers, --set key.path=value and --grid key=v1,v2,...
//
// The input is split into lines; a line starting with "--grid " is a --grid option (the rest of
// the line), any other line a --set option. Contract:
//   - parse_override / parse_grid either succeed or throw scenario::ScenarioError located at
//     "--set[N]:1:col" / "--grid[N]:1:col", N the option's 1-based index among its kind and col
//     within the option text (1 .. length + 1);
//   - load_scenario(shipped file, the --set options) either returns a Scenario or throws a
//     ScenarioError located at a --set option or in a shipped file;
//   - with a small grid (at most 8 points), plan_sweep does the same for the whole sweep;
//   - nothing else escapes, nothing is written.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "engine/run/sweep.hpp"
#include "engine/scenario/overrides.hpp"
#include "engine/scenario/scenario.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

namespace fs = std::filesystem;
using bcisim::fuzz::require;
using bcisim::fuzz::violated;
using bcisim::scenario::ScenarioError;

constexpr std::string_view kBase = "rakshit2020_proposed_oracle.yaml";  // extends three others

struct Folder {
  fs::path dir;
  std::set<std::string> files;
  std::set<std::string> shown;  // file names in messages: the shipped copies
};

const Folder& folder() {
  static const Folder f = [] {
    Folder made;
    made.dir = bcisim::fuzz::scratch_dir("overrides");
    made.files = bcisim::fuzz::copy_shipped_scenarios(made.dir);
    for (const auto& name : made.files) made.shown.insert((made.dir / name).string());
    return made;
  }();
  return f;
}

// "<kind>[N]:1:col: " with col in 1 .. length + 1 of that option's text.
bool located_at_option(std::string_view line, std::string_view kind, const std::vector<std::string>& options) {
  for (std::size_t n = 0; n < options.size(); ++n) {
    const std::string prefix = std::string(kind) + "[" + std::to_string(n + 1) + "]:1:";
    if (!line.starts_with(prefix)) continue;
    std::size_t i = prefix.size();
    std::size_t column = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9' && column <= options[n].size() + 1)
      column = column * 10 + static_cast<std::size_t>(line[i++] - '0');
    return column >= 1 && column <= options[n].size() + 1 && line.substr(i, 2) == ": ";
  }
  return false;
}

void require_located(const ScenarioError& e, const std::vector<std::string>& sets, const std::vector<std::string>& grids) {
  const std::string text = e.what();
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = std::string_view(text).substr(start, end - start);
    const bool ok = line.starts_with("... and ") || located_at_option(line, "--set", sets) ||
                    located_at_option(line, "--grid", grids) || bcisim::fuzz::starts_with_location(line, folder().shown);
    require(ok, "every error line is located at an option (--set[N]:1:col) or a file:line:col", std::string(line));
    start = end + 1;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Folder& f = folder();
  std::vector<std::string> sets, grids;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  while (start <= input.size()) {
    const std::size_t end = std::min(input.find('\n', start), input.size());
    const std::string_view line = input.substr(start, end - start);
    if (line.starts_with("--grid ")) grids.emplace_back(line.substr(7));
    else if (!line.empty()) sets.emplace_back(line);
    start = end + 1;
  }
  if (sets.size() + grids.size() > 16) return -1;  // longer inputs add nothing but time: not kept

  try {
    for (std::size_t n = 0; n < sets.size(); ++n) {
      try {
        (void)bcisim::scenario::parse_override(sets[n], static_cast<int>(n + 1));
      } catch (const ScenarioError& e) {
        require(located_at_option(e.what(), "--set", sets) && std::string_view(e.what()).starts_with("--set[" + std::to_string(n + 1) + "]"),
                "a --set parse error is located at its own option", e.what());
      }
    }
    std::vector<bcisim::run::GridAxis> axes;
    try {
      axes = bcisim::run::parse_grid(grids);
    } catch (const ScenarioError& e) {
      require(located_at_option(e.what(), "--grid", grids), "a --grid parse error is located at a --grid option", e.what());
    }
    const fs::path base = f.dir / kBase;
    try {
      (void)bcisim::scenario::load_scenario(base, sets);
    } catch (const ScenarioError& e) {
      require_located(e, sets, grids);
    }
    std::size_t points = axes.empty() ? 0 : 1;
    for (const auto& axis : axes) {
      points *= std::max<std::size_t>(axis.values.size(), 1);
      if (points > 8) break;  // (and no overflow)
    }
    if (points > 0 && points <= 8) {
      try {
        (void)bcisim::run::plan_sweep(base, sets, grids);
      } catch (const ScenarioError& e) {
        require_located(e, sets, grids);
      }
    }
  } catch (const std::exception& e) {
    violated("only ScenarioError escapes the option parsers and the loader", e.what());
  }
  bcisim::fuzz::require_nothing_written(f.dir, f.files);
  return 0;
}
