// `bcisim cache warm FILE [--grid ...] [--set ...] [-j N]` (issue 18): fills the calibration
// cache with every subject's calibration that the scenario, or each point of its sweep grid,
// needs (engine/run/rakshit2020/calibration_warmup.hpp), so that the points of a sweep run on a
// cluster read the calibrations instead of each task calibrating the same subjects.
#include <algorithm>
#include <atomic>
#include <iostream>
#include <thread>

#include "engine/cli/commands.hpp"
#include "engine/cli/terminal_progress.hpp"
#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/rakshit2020/calibration_warmup.hpp"
#include "engine/run/sweep.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace bcisim::cli {

int cache_warm_command(const CacheWarmArgs& args) {
  std::vector<scenario::Scenario> scenarios;  // the scenario, or every point of its grid
  try {
    const scenario::Scenario shipped = scenario::load_scenario(args.scenario_file, args.set_overrides);
    const std::vector<std::string> grid = args.grid.empty() ? shipped.sweep.grid : args.grid;
    if (grid.empty()) {
      scenarios.push_back(shipped);
    } else {
      for (const run::SweepPoint& p : run::plan_sweep(args.scenario_file, args.set_overrides, grid).points)
        scenarios.push_back(scenario::load_scenario(args.scenario_file, p.set_overrides));
    }
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const std::filesystem::path cache_dir = run::default_calibration_cache();
  const std::vector<run::SubjectCalibration> needed = run::calibrations_needed(scenarios);
  if (needed.empty()) {
    std::cout << "cache warm: " << args.scenario_file.string()
              << " calibrates nothing into the cache (only a rakshit2020/closed_loop run with a real or reference decoder and online.cache: true does)\n";
    return kExitOk;
  }
  run::set_worker_threads(args.jobs > 0 ? static_cast<std::size_t>(args.jobs) : std::max(1u, std::thread::hardware_concurrency()));
  std::vector<run::WarmedCalibration> warmed(needed.size());
  try {
    run::parallel_for(needed.size(), [&](std::size_t i) { warmed[i] = run::warm_calibration(needed[i], cache_dir); }, terminal_progress(),
                      "calibrations");
  } catch (const std::exception& e) {
    std::cerr << "bcisim: cache warm failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
  if (terminal_progress()) std::cerr << "\n";
  std::size_t cached = 0, failed = 0;
  for (std::size_t i = 0; i < needed.size(); ++i) {
    if (!warmed[i].failure.empty()) {
      ++failed;
      // A run of the point reports the same failure for the subject and goes on with the next.
      std::cerr << "cache warm: subject " << needed[i].subject << ": calibration failed: " << warmed[i].failure << " (nothing cached)\n";
    } else if (warmed[i].already_cached) {
      ++cached;
    }
  }
  std::cout << "cache warm: " << scenarios.size() << (scenarios.size() == 1 ? " scenario" : " points") << " need " << needed.size()
            << " subject calibrations: " << needed.size() - cached - failed << " calibrated now, " << cached << " already cached, " << failed
            << " failed; cache " << cache_dir.string() << "\n";
  return kExitOk;
}

}  // namespace bcisim::cli
