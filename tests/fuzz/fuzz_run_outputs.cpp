// Fuzz harness: the readers of run output that `bcisim sweep` (resume, sweep.csv) and
// `bcisim regress` use: metrics.json, trials.csv, files.sha256 and tolerances.yaml.
//
// A run folder and a baseline folder are set up from the committed baseline of the `plant`
// regression scenario; the input's first byte chooses which of six files it replaces, the rest
// of the input is that file's content. Contract:
//   - compare_with_baseline never throws: a file it cannot read is the comparison's failure;
//   - point_state and sweep_table never throw, and a point whose metrics.json is not a JSON
//     document is marked failed in the table (never read as a success);
//   - load_tolerances either returns or throws scenario::ScenarioError located at
//     tolerances.yaml:line:col;
//   - nothing is written to either folder.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/run/regression/comparison.hpp"
#include "engine/run/regression/tolerances.hpp"
#include "engine/run/sweep.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {
namespace fs = std::filesystem;
using bcisim::fuzz::require;

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Setup {
  fs::path sweep_dir, run_dir, baseline_dir, tolerances_file;
  bcisim::run::SweepPlan plan;
  std::string metrics, trials, digests, tolerances, resolved;  // the originals
};

const Setup& setup() {
  static const Setup s = [] {
    Setup made;
    const fs::path root = bcisim::fuzz::scratch_dir("run-outputs");
    const fs::path source = fs::path(BCISIM_SOURCE_DIR) / "results/baselines";
    made.metrics = read_text(source / "plant/metrics.json");
    made.trials = read_text(source / "plant/trials.csv");
    made.digests = read_text(source / "plant/files.sha256");
    made.tolerances = read_text(source / "tolerances.yaml");
    made.resolved = "name: plant\n";
    made.sweep_dir = root / "sweep";
    bcisim::run::SweepPoint point;
    point.dir_name = "000_plant.gain=1";
    point.resolved_yaml = made.resolved;
    made.plan.points.push_back(point);
    made.run_dir = bcisim::run::point_dir(made.sweep_dir, point);
    made.baseline_dir = root / "baseline";
    made.tolerances_file = root / "tolerances.yaml";
    fs::create_directories(made.run_dir);
    fs::create_directories(made.baseline_dir);
    return made;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Setup& s = setup();
  const std::string_view fuzzed(reinterpret_cast<const char*>(data) + 1, size - 1);
  const unsigned target = data[0] % 6;
  auto pick = [&](unsigned which, const std::string& original) { return target == which ? std::string(fuzzed) : original; };
  const std::string run_metrics = pick(0, s.metrics);
  bcisim::fuzz::write_bytes(s.run_dir / "metrics.json", run_metrics);
  bcisim::fuzz::write_bytes(s.run_dir / "trials.csv", pick(1, s.trials));
  bcisim::fuzz::write_bytes(s.run_dir / "scenario.resolved.yaml", s.resolved);
  bcisim::fuzz::write_bytes(s.baseline_dir / "metrics.json", pick(2, s.metrics));
  bcisim::fuzz::write_bytes(s.baseline_dir / "trials.csv", pick(3, s.trials));
  bcisim::fuzz::write_bytes(s.baseline_dir / "files.sha256", pick(4, s.digests));
  bcisim::fuzz::write_bytes(s.tolerances_file, pick(5, s.tolerances));

  try {
    bcisim::run::regression::Tolerances tolerances;
    try {
      tolerances = bcisim::run::regression::load_tolerances(s.tolerances_file);
    } catch (const bcisim::scenario::ScenarioError& e) {
      require(bcisim::fuzz::starts_with_location(e.what(), {s.tolerances_file.string()}),
              "a tolerances error is located at tolerances.yaml:line:col", e.what());
    }
    const auto comparison = bcisim::run::regression::compare_with_baseline("plant", s.run_dir, s.baseline_dir, tolerances);
    (void)comparison.regressed();

    (void)bcisim::run::point_state(s.sweep_dir, s.plan.points.front());
    const auto table = bcisim::run::sweep_table(s.plan, s.sweep_dir, {bcisim::run::PointOutcome{true, {}}}, {"analysis", "trials"});
    require(table.rows.size() == 1 && table.outcomes.size() == 1, "one row per point");
    if (!nlohmann::json::accept(run_metrics))
      require(!table.outcomes.front().ok, "a point whose metrics.json is not JSON is failed, not a success");
  } catch (const std::exception& e) {
    bcisim::fuzz::violated("the regress and sweep readers throw nothing but a located tolerances error", e.what());
  }
  bcisim::fuzz::require_nothing_written(s.run_dir, {"metrics.json", "trials.csv", "scenario.resolved.yaml"});
  bcisim::fuzz::require_nothing_written(s.baseline_dir, {"metrics.json", "trials.csv", "files.sha256"});
  return 0;
}
