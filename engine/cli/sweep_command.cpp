// `bcisim sweep`: the grid, its points and the summary files are engine/run/sweep.hpp; this file
// decides which points to run, runs them as `bcisim run` child processes (at most -j at once),
// and reports on stderr (notes, failures, progress on a terminal) and stdout (the final table).
//
// The same sweep can also be run one point at a time by another engine (issue 18: Slurm job
// arrays, GNU parallel; README "Sweeps on a cluster"):
//   --plan          writes DIR/sweep.json (every point "planned") and DIR/points.txt; runs nothing
//   --point N       runs point N (--points A-B: A to B) of the plan in DIR/sweep.json, skipping a
//                   complete one; a failure's reason goes to DIR/logs/<point>.failed
//   --collect DIR   writes sweep.csv and sweep.json from the complete points, the bytes a local
//                   sweep writes; exit 1 naming every point missing (or failed)
// Each point is the same `bcisim run` child whichever engine starts it, so the bytes are the same.
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <system_error>

#include "engine/cli/child_process.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/interrupts.hpp"
#include "engine/cli/terminal_progress.hpp"
#include "engine/run/metric_catalog.hpp"
#include "engine/run/sweep.hpp"
#include "engine/run/text_format.hpp"
#include "engine/scenario/document_loader.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace bcisim::cli {
namespace {
namespace fs = std::filesystem;

// Metric columns shown in the stdout table; sweep.csv has all of them. The figures a user sweeps
// for come first when present (Table IX's for a closed loop, Table V's for the decoders, the
// margin for the plant), then other means.
constexpr std::size_t kShownMetricColumns = 6;
constexpr std::string_view kHeadlineMetrics[] = {
    "control.ess_pct.mean", "control.overshoot_pct.mean", "control.settling_s.mean", "control.success_pct", "control.failed",
    "ssvep.ca", "mi.ca", "p300.ca", "ssvep.kappa", "mi.kappa", "p300.kappa",
    "analysis.stability_margin_gain", "analysis.linear_step.peak_overshoot_pct", "analysis.linear_step.settling_time_2pct_s"};

// --metrics PREFIX: a dotted key path with no empty segment (reported like a --set key).
// Each prefix must name metrics the scenario's experiment writes (engine/run/metric_catalog.hpp),
// checked before anything runs. Prefixes from --metrics are located at "--metrics[N]:1:col",
// those from the file's sweep.metrics at their line in the file.
void check_metric_prefixes(const std::vector<std::string>& prefixes, bool from_command_line, const fs::path& scenario_file,
                           scenario::Experiment experiment) {
  for (std::size_t i = 0; i < prefixes.size(); ++i) {
    const std::string& p = prefixes[i];
    auto origin_at = [&](std::size_t column) {
      if (from_command_line) return scenario::Origin{"--metrics[" + std::to_string(i + 1) + "]", 1, static_cast<int>(column) + 1};
      const scenario::Tree tree = scenario::load_document(scenario_file);
      const scenario::MapEntry* sweep = tree.find("sweep");
      const scenario::MapEntry* metrics = sweep != nullptr ? sweep->value.find("metrics") : nullptr;
      if (metrics != nullptr && i < metrics->value.items.size()) {
        scenario::Origin o = metrics->value.items[i].origin;
        o.column += static_cast<int>(column);
        return o;
      }
      return scenario::Origin{scenario_file.string(), 0, 0};
    };
    const std::string key = from_command_line ? p : "sweep.metrics[" + std::to_string(i) + "]";
    for (std::size_t start = 0;;) {
      const std::size_t dot = p.find('.', start);
      const std::size_t end = dot == std::string::npos ? p.size() : dot;
      if (end == start) {
        throw scenario::ScenarioError(origin_at(start), key, "a key path of metrics.json such as control or analysis.linear_step",
                                      "an empty path segment");
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    if (const auto problem = run::check_metric_prefix(experiment, p)) {
      throw scenario::ScenarioError::with_message(origin_at(problem->segment_start), key, problem->message);
    }
  }
}

// A number cell shortened for the terminal ("4.109644197594607" -> "4.10964"); other text as is.
std::string display_cell(const std::string& text) {
  if (text.empty()) return text;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return text;
  return run::format_double("%.6g", v);
}

void print_table(const run::SweepTable& table, const fs::path& csv) {
  // Grid columns, a few metric columns (means first: "control.ess_pct.mean" says more than its
  // ".ci95" or ".n"), status.
  std::vector<std::size_t> shown;
  for (std::size_t c = 0; c < table.first_metric_column; ++c) shown.push_back(c);
  std::vector<std::size_t> metrics;
  for (const std::string_view headline : kHeadlineMetrics) {
    for (std::size_t c = table.first_metric_column; c < table.first_metric_column + table.metric_columns; ++c)
      if (table.header[c] == headline && metrics.size() < kShownMetricColumns) metrics.push_back(c);
  }
  std::vector<std::size_t> others;
  for (std::size_t c = table.first_metric_column; c < table.first_metric_column + table.metric_columns; ++c)
    if (std::find(metrics.begin(), metrics.end(), c) == metrics.end()) others.push_back(c);
  std::stable_partition(others.begin(), others.end(), [&](std::size_t c) { return table.header[c].ends_with(".mean"); });
  for (const std::size_t c : others)
    if (metrics.size() < kShownMetricColumns) metrics.push_back(c);
  shown.insert(shown.end(), metrics.begin(), metrics.end());
  const std::size_t status_column = table.header.size() - 1;
  shown.push_back(status_column);

  // A point whose run succeeded but some of whose movements failed (a joint limit) says so.
  std::size_t failed_column = table.header.size(), movements_column = table.header.size();
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (table.header[c] == "control.failed") failed_column = c;
    if (table.header[c] == "control.movements") movements_column = c;
  }
  auto status_text = [&](const std::vector<std::string>& row) {
    std::string status = row[status_column];
    if (status == "ok" && failed_column < row.size() && !row[failed_column].empty() && row[failed_column] != "0") {
      status += " (" + row[failed_column] + (movements_column < row.size() ? " of " + row[movements_column] : std::string()) + " movements failed)";
    }
    return status;
  };

  // An empty metric cell of a successful point is a statistic over nothing (metrics.json null).
  auto cell_text = [&](const std::vector<std::string>& row, std::size_t c) {
    if (c == status_column) return status_text(row);
    if (c >= table.first_metric_column && row[c].empty() && row[status_column] == "ok") return std::string("n/a");
    return display_cell(row[c]);
  };
  std::vector<std::size_t> width(shown.size());
  for (std::size_t s = 0; s < shown.size(); ++s) {
    width[s] = table.header[shown[s]].size();
    for (const auto& row : table.rows) width[s] = std::max(width[s], cell_text(row, shown[s]).size());
  }
  auto print_row = [&](auto cell) {
    std::string line;
    for (std::size_t s = 0; s < shown.size(); ++s) {
      std::string text = cell(shown[s]);
      if (s + 1 < shown.size()) text.resize(width[s] + 2, ' ');
      line += text;
    }
    std::cout << line << "\n";
  };
  print_row([&](std::size_t c) { return table.header[c]; });
  for (const auto& row : table.rows) print_row([&](std::size_t c) { return cell_text(row, c); });
  if (table.metric_columns > kShownMetricColumns) {
    std::cout << "(" << table.metric_columns - kShownMetricColumns << " more metric columns in " << csv.string() << ")\n";
  }
}

// Removes a file if it is there; a leftover summary of an earlier sweep must not look current.
void remove_if_present(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
  if (ec) throw std::runtime_error("cannot remove " + path.string() + ": " + ec.message());
}

}  // namespace

namespace {

// The metric prefixes of sweep.csv: --metrics, else the file's sweep.metrics, whose default
// `control` stands for each experiment's own figures.
std::vector<std::string> sweep_metrics(const SweepArgs& args, const scenario::Scenario& shipped) {
  std::vector<std::string> metrics = args.metrics;
  const bool from_command_line = !metrics.empty();
  if (metrics.empty()) metrics = shipped.sweep.metrics;
  if (!from_command_line && metrics == scenario::SweepConfig{}.metrics) {
    switch (shipped.experiment) {
      case scenario::Experiment::kClosedLoop: break;
      case scenario::Experiment::kPlantStep: metrics = {"analysis"}; break;
      case scenario::Experiment::kDecoders: metrics = shipped.rakshit2020.evaluation.decoders; break;
      case scenario::Experiment::kSynth:
      case scenario::Experiment::kHa2021Synth:
      case scenario::Experiment::kBhattacharyyaSynth: metrics = {"sampling_rate_hz"}; break;
      case scenario::Experiment::kBhattacharyyaOffline: metrics = {"classifiers"}; break;
      case scenario::Experiment::kBhattacharyyaPlanner: metrics = {"optimizers"}; break;
      case scenario::Experiment::kBhattacharyyaOnline: metrics = {"successful_hits_pct", "deviation_unsuccessful_pct", "targets"}; break;
      case scenario::Experiment::kHa2021Offline: metrics = {"eb", "ssvep", "emg"}; break;
      case scenario::Experiment::kHa2021Meal: metrics = {"meal"}; break;
      case scenario::Experiment::kRealismBenchmarks: metrics = {"benchmarks"}; break;
    }
  }
  check_metric_prefixes(metrics, from_command_line, args.scenario_file, shipped.experiment);
  return metrics;
}

// The points without a complete directory of their own scenario (all of them with --force).
std::vector<std::size_t> points_to_run(const run::SweepPlan& plan, const fs::path& out, bool force) {
  std::vector<std::size_t> todo;
  std::size_t complete = 0;
  for (const run::SweepPoint& p : plan.points) {
    const run::PointState state = run::point_state(out, p);
    if (state == run::PointState::kComplete && !force) {
      ++complete;
      continue;
    }
    if (state == run::PointState::kStale && !force) {
      std::cerr << "sweep: " << run::point_dir(out, p).string() << " holds a run of another scenario (the file or --set changed); recomputing it\n";
    }
    todo.push_back(p.index);
  }
  if (complete > 0) {
    std::cerr << "sweep: " << complete << " of " << plan.points.size() << " points already complete in " << (out / "points").string()
              << ", not re-run (--force recomputes them)\n";
  }
  return todo;
}

// Runs the points of `todo` as `bcisim run` children, at most `jobs` at once; a point's outcome
// is its run's (skipped points keep theirs: complete). Stops starting points once `children`
// is stopping (an interrupt); the stopped ones are no failures.
void run_points(const run::SweepPlan& plan, const fs::path& out, const std::vector<std::size_t>& todo, std::size_t jobs, ChildGroup& children,
                std::vector<run::PointOutcome>& outcomes) {
  const std::string executable = current_executable().string();
  const run::Progress progress = terminal_progress();
  std::map<pid_t, std::size_t> running;  // pid -> point index
  std::size_t next = 0, done = 0;
  run::report(progress, "sweep points", 0, static_cast<std::int64_t>(todo.size()));
  while ((next < todo.size() && !children.stopping()) || !running.empty()) {
    while (running.size() < jobs && next < todo.size() && !children.stopping()) {
      const run::SweepPoint& p = plan.points[todo[next++]];
      std::vector<std::string> argv{executable};
      for (std::string& word : run::point_run_arguments(plan.scenario_file, p, out)) argv.push_back(std::move(word));
      try {
        running.emplace(children.spawn(argv, run::point_log(out, p)), p.index);
      } catch (const std::system_error& e) {
        if (children.stopping()) break;
        outcomes[p.index] = run::PointOutcome{false, e.what()};
        std::cerr << "sweep: point " << p.dir_name << " failed: " << e.what() << "\n";
        run::report(progress, "sweep points", static_cast<std::int64_t>(++done), static_cast<std::int64_t>(todo.size()));
      }
    }
    if (running.empty()) continue;
    const ChildExit exit = wait_any_child();
    const auto it = running.find(exit.pid);
    if (it == running.end()) continue;  // not one of ours
    const run::SweepPoint& p = plan.points[it->second];
    running.erase(it);
    children.forget(exit.pid);
    if (children.stopping()) continue;  // stopped by the interrupt: not a failure of the point
    run::PointOutcome& outcome = outcomes[p.index];
    if (exit.exited && exit.code == kExitOk) {
      outcome = run::point_state(out, p) == run::PointState::kComplete
                    ? run::PointOutcome{true, {}}
                    : run::PointOutcome{false, "the run ended with exit code 0 but left no complete " + run::point_dir(out, p).string()};
    } else {
      outcome = run::PointOutcome{false, run_failure_reason(exit, run::point_log(out, p))};
    }
    if (!outcome.ok) {
      if (progress) std::cerr << "\n";
      std::cerr << "sweep: point " << p.dir_name << " failed: " << outcome.failure << " (log: " << run::point_log(out, p).string() << ")\n";
    }
    run::report(progress, "sweep points", static_cast<std::int64_t>(++done), static_cast<std::int64_t>(todo.size()));
  }
}

// sweep.csv, sweep.json and the table on stdout.
int write_summary(const run::SweepPlan& plan, const fs::path& out, const std::vector<run::PointOutcome>& outcomes,
                  const std::vector<std::string>& metrics) {
  const run::SweepTable table = run::sweep_table(plan, out, outcomes, metrics);
  const bool any_ok = std::any_of(table.outcomes.begin(), table.outcomes.end(), [](const auto& o) { return o.ok; });
  if (table.metric_columns == 0 && any_ok) {
    std::cerr << "sweep: no numeric metric under";
    for (const std::string& m : metrics) std::cerr << " '" << m << "'";
    std::cerr << " in the points' metrics.json; choose others with --metrics PREFIX (e.g. --metrics analysis)\n";
  }
  run::write_file_atomically(out / "sweep.csv", run::to_csv(table));
  run::write_file_atomically(out / "sweep.json", run::sweep_json(plan, table, metrics));
  const std::size_t total = plan.points.size();
  const auto failed = static_cast<std::size_t>(std::count_if(table.outcomes.begin(), table.outcomes.end(), [](const auto& o) { return !o.ok; }));
  std::cout << "sweep of " << plan.scenario_file.string() << ": " << total << " points, " << total - failed << " ok, " << failed << " failed\n";
  print_table(table, out / "sweep.csv");
  std::cout << "results in " << (out / "sweep.csv").string() << ", " << (out / "sweep.json").string() << "\n";
  return failed == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

namespace {

constexpr std::string_view kSweepEntries[] = {"points", "logs", "sweep.csv", "sweep.json", "points.txt"};

// The folders every mode that runs or plans points writes into.
void create_sweep_folders(const fs::path& out) {
  fs::create_directories(out / "points");
  fs::create_directories(out / "logs");
}

// The plan (its grid expanded, no point's scenario loaded yet: run::load_points) and the metric
// prefixes of FILE with the user's options (a local sweep, --plan, and --point with FILE).
// Throws scenario::ScenarioError.
struct PreparedSweep {
  run::SweepPlan plan;
  std::vector<std::string> metrics;
};
PreparedSweep prepare_sweep(const SweepArgs& args) {
  // No --grid / --metrics: what the scenario file ships (sweep.grid, sweep.metrics), e.g.
  // Table X's lambda sweep.
  const scenario::Scenario shipped = scenario::load_scenario(args.scenario_file, args.set_overrides);
  PreparedSweep prepared;
  prepared.metrics = sweep_metrics(args, shipped);
  std::vector<std::string> grid = args.grid;
  if (grid.empty()) grid = shipped.sweep.grid;
  if (grid.empty()) {
    throw scenario::ScenarioError::with_message(scenario::Origin{args.scenario_file.string(), 0, 0}, "sweep.grid",
                                                "no --grid given and the scenario has no sweep.grid");
  }
  prepared.plan = run::expand_grid(args.scenario_file, args.set_overrides, grid);
  return prepared;
}

// The plan recorded in DIR/sweep.json (by --plan or a finished sweep), no point loaded yet.
// plan.scenario_file is the file to load (under the planning folder when the recorded path is
// relative); `recorded` gets the path as recorded, for sweep.json.
PreparedSweep recorded_sweep(const fs::path& dir, fs::path* recorded = nullptr) {
  const fs::path file = dir / "sweep.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw scenario::ScenarioError::with_message(scenario::Origin{file.string(), 0, 0}, "",
                                                "no sweep plan here: run `bcisim sweep FILE [--grid ...] --out " + dir.string() + " --plan` first");
  }
  const run::SweepRequest request = run::read_sweep_request(file);
  PreparedSweep prepared;
  prepared.plan = run::expand_grid(run::scenario_to_load(request), request.user_overrides, request.grid_options);
  prepared.metrics = request.metrics;
  if (recorded != nullptr) *recorded = request.scenario_file;
  return prepared;
}

// "--point N" / "--points A-B" against a plan of `count` points. Throws scenario::ScenarioError
// located at the option.
run::PointRange parse_point_range(const std::string& text, std::size_t count) {
  const scenario::Origin at{"--point", 1, 1};
  auto number = [&](std::string_view digits) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string_view::npos) {
      throw scenario::ScenarioError(at, "--point/--points", "a point index N or a range A-B (0-based)", "'" + text + "'");
    }
    return static_cast<std::size_t>(std::stoul(std::string(digits)));
  };
  const std::size_t dash = text.find('-');
  run::PointRange r;
  r.first = number(std::string_view(text).substr(0, dash));
  r.last = dash == std::string::npos ? r.first : number(std::string_view(text).substr(dash + 1));
  if (r.first > r.last) throw scenario::ScenarioError(at, "--point/--points", "a range A-B with A <= B", "'" + text + "'");
  if (r.last >= count) {
    throw scenario::ScenarioError(at, "--point/--points", "points of the plan, 0-" + std::to_string(count - 1) + " (" + std::to_string(count) + " points)",
                                  "'" + text + "'");
  }
  return r;
}

// Runs the points `todo` of `plan` into `out`, stopping on SIGINT / SIGTERM; returns the exit
// code of the interrupt, or 0 (the outcomes are in `outcomes`).
int run_interruptibly(const run::SweepPlan& plan, const fs::path& out, const std::vector<std::size_t>& todo, std::size_t jobs,
                      std::vector<run::PointOutcome>& outcomes, const char* how_to_resume) {
  // SIGINT / SIGTERM: stop the running points (each removes its partial directory), start no
  // more, keep the complete ones, say how to resume.
  ChildGroup children;
  const InterruptWatcher watcher([&children](int) { children.stop_all(SIGTERM); });
  run_points(plan, out, todo, jobs, children, outcomes);
  if (const int signo = watcher.received(); signo != 0) {
    // Of the points this process had in hand (a worker of --points loads only its own).
    std::size_t kept = 0, in_hand = 0;
    for (const run::SweepPoint& p : plan.points) {
      if (p.resolved_yaml.empty()) continue;
      ++in_hand;
      kept += run::point_state(out, p) == run::PointState::kComplete ? 1 : 0;
    }
    if (terminal_progress()) std::cerr << "\n";
    std::cerr << "sweep: interrupted by " << signal_name(signo) << ": " << kept << " of " << in_hand << " points complete in " << (out / "points").string()
              << " (kept); the points that were running were stopped and left nothing; " << how_to_resume << "\n";
    return InterruptWatcher::exit_code(signo);
  }
  return 0;
}

std::string shell_quoted_path(const fs::path& path) { return run::shell_quoted(path.string()); }

// --plan: DIR/sweep.json and DIR/points.txt.
int plan_command(const SweepArgs& args, const PreparedSweep& prepared) {
  const fs::path& out = args.out_dir;
  create_sweep_folders(out);
  remove_if_present(out / "sweep.csv");
  const fs::path executable = current_executable();
  run::write_file_atomically(out / "points.txt",
                             run::points_txt(prepared.plan, executable, fs::absolute(args.scenario_file), fs::absolute(out)));
  run::write_file_atomically(out / "sweep.json", run::planned_sweep_json(prepared.plan, prepared.metrics, fs::current_path()));
  std::size_t complete = 0;
  for (const run::SweepPoint& p : prepared.plan.points) complete += run::point_state(out, p) == run::PointState::kComplete ? 1 : 0;
  std::cout << "sweep of " << args.scenario_file.string() << ": " << prepared.plan.points.size() << " points planned in " << out.string() << " ("
            << complete << " already complete)\n"
            << "  the points: " << (out / "points.txt").string() << " (index, then the exact bcisim run command)\n"
            << "  run point N: " << shell_quoted_path(executable) << " sweep --out " << shell_quoted_path(fs::absolute(out)) << " --point N\n"
            << "  then:        " << shell_quoted_path(executable) << " sweep --collect " << shell_quoted_path(fs::absolute(out)) << "\n";
  return kExitOk;
}

// --point / --points: those points of the plan, each skipped when complete.
int points_command(const SweepArgs& args, const PreparedSweep& prepared, run::PointRange range) {
  const fs::path& out = args.out_dir;
  const run::SweepPlan& plan = prepared.plan;
  create_sweep_folders(out);
  std::vector<std::size_t> todo;
  for (std::size_t i = range.first; i <= range.last; ++i) {
    const run::SweepPoint& p = plan.points[i];
    const run::PointState state = run::point_state(out, p);
    if (state == run::PointState::kComplete && !args.force) {
      std::cerr << "sweep: point " << p.dir_name << " is complete, not re-run (--force recomputes it)\n";
      continue;
    }
    if (state == run::PointState::kStale) {
      std::cerr << "sweep: " << run::point_dir(out, p).string() << " holds a run of another scenario; recomputing it\n";
    }
    todo.push_back(i);
  }
  std::vector<run::PointOutcome> outcomes(plan.points.size(), run::PointOutcome{true, {}});
  const std::size_t jobs = std::min<std::size_t>(static_cast<std::size_t>(args.jobs), std::max<std::size_t>(todo.size(), 1));
  if (const int interrupted = run_interruptibly(plan, out, todo, jobs, outcomes, "run the same command again to resume."); interrupted != 0) {
    return interrupted;
  }
  std::size_t failed = 0;
  for (const std::size_t i : todo) {
    const run::SweepPoint& p = plan.points[i];
    const fs::path record = run::point_failure_file(out, p);
    if (outcomes[i].ok) {
      remove_if_present(record);
    } else {
      ++failed;
      run::write_file_atomically(record, outcomes[i].failure + "\n");
    }
  }
  std::cout << "sweep points " << range.first << "-" << range.last << " of " << plan.points.size() << ": " << todo.size() << " run, "
            << (range.last - range.first + 1 - todo.size()) << " already complete, " << failed << " failed\n";
  return failed == 0 ? kExitOk : kExitRunFailed;
}

// --collect DIR: the summary of a sweep whose points other processes ran.
int collect_command(const fs::path& dir) {
  fs::path recorded_scenario;
  PreparedSweep prepared = recorded_sweep(dir, &recorded_scenario);
  run::SweepPlan& plan = prepared.plan;
  run::load_points(plan);
  std::vector<run::PointOutcome> outcomes(plan.points.size(), run::PointOutcome{true, {}});
  std::vector<std::string> missing;
  for (const run::SweepPoint& p : plan.points) {
    switch (run::point_state(dir, p)) {
      case run::PointState::kComplete: break;
      case run::PointState::kStale: missing.push_back(p.dir_name + " (holds a run of another scenario)"); break;
      case run::PointState::kMissing: {
        std::ifstream record(run::point_failure_file(dir, p));
        std::string reason;
        if (record && std::getline(record, reason) && !reason.empty()) {
          outcomes[p.index] = run::PointOutcome{false, reason};  // failed: listed in sweep.csv, as a local sweep does
        } else {
          missing.push_back(p.dir_name + " (not run, or still running)");
        }
        break;
      }
    }
  }
  if (!missing.empty()) {
    std::cerr << "sweep: " << missing.size() << " of " << plan.points.size() << " points of " << dir.string() << " are not complete:\n";
    for (const std::string& m : missing) std::cerr << "  " << m << "\n";
    std::cerr << "sweep: no sweep.csv written; run those points (bcisim sweep --out " << dir.string() << " --point N) and collect again\n";
    return kExitRunFailed;
  }
  for (const run::SweepPoint& p : plan.points) {
    if (!outcomes[p.index].ok) std::cerr << "sweep: point " << p.dir_name << " failed: " << outcomes[p.index].failure << "\n";
  }
  plan.scenario_file = recorded_scenario;  // sweep.json names the file as the user gave it
  remove_if_present(dir / "sweep.csv");
  return write_summary(plan, dir, outcomes, prepared.metrics);
}

// The whole sweep on this machine, -j points at a time, resuming complete points.
int local_sweep(const SweepArgs& args, const PreparedSweep& prepared) {
  const run::SweepPlan& plan = prepared.plan;
  const fs::path& out = args.out_dir;
  const std::size_t total = plan.points.size();
  create_sweep_folders(out);
  remove_if_present(out / "sweep.csv");
  remove_if_present(out / "sweep.json");

  const std::vector<std::size_t> todo = points_to_run(plan, out, args.force);
  const std::size_t jobs = std::min<std::size_t>(static_cast<std::size_t>(args.jobs), std::max<std::size_t>(todo.size(), 1));
  if (!todo.empty()) std::cerr << "sweep: running " << todo.size() << " of " << total << " points, " << jobs << " at a time\n";

  // Every point starts as "complete" (skipped ones are); those that run get their own outcome.
  std::vector<run::PointOutcome> outcomes(total, run::PointOutcome{true, {}});
  if (const int interrupted = run_interruptibly(plan, out, todo, jobs, outcomes, "no sweep.csv. Run the same command again to resume.");
      interrupted != 0) {
    return interrupted;
  }
  return write_summary(plan, out, outcomes, prepared.metrics);
}

}  // namespace

int sweep_command(const SweepArgs& args) {
  // Which mode, and are its arguments there (bad input: exit 2 before anything is written).
  const bool has_file = !args.scenario_file.empty();
  auto usage = [](const std::string& what) {
    std::cerr << "bcisim sweep: " << what << "\n";
    return kExitBadInput;
  };
  if (args.collect_dir) {
    if (has_file || !args.out_dir.empty() || args.plan || args.points || !args.grid.empty() || !args.set_overrides.empty() || !args.metrics.empty()) {
      return usage("--collect DIR reads everything from DIR/sweep.json: give it alone");
    }
  } else if (args.out_dir.empty()) {
    return usage("--out DIR is required");
  } else if (args.plan && args.points) {
    return usage("--plan runs nothing and --point runs points: give one of them");
  } else if (!has_file && !args.points) {
    return usage("a scenario FILE is required (only --point and --collect read the plan from the sweep directory)");
  } else if (!has_file && (!args.grid.empty() || !args.set_overrides.empty() || !args.metrics.empty())) {
    return usage("--grid, --set and --metrics go with a scenario FILE; --point without FILE runs the plan in " + args.out_dir.string() +
                 "/sweep.json as planned");
  }

  try {
    if (args.collect_dir) return collect_command(*args.collect_dir);

    // A worker of an array job (--point without FILE) reads the recorded plan; either way only
    // the points it runs are loaded (the grid alone gives the point count).
    PreparedSweep prepared = has_file ? prepare_sweep(args) : recorded_sweep(args.out_dir);
    std::optional<run::PointRange> range;
    if (args.points) range = parse_point_range(*args.points, prepared.plan.points.size());
    run::load_points(prepared.plan, range);
    if (!args.points) {
      if (!accept_output_target(args.out_dir, run::inspect_output_target(args.out_dir, kSweepEntries, "sweep"), args.force,
                                "resuming the earlier sweep there")) {
        return kExitBadInput;
      }
    }
    if (args.plan) return plan_command(args, prepared);
    if (range) return points_command(args, prepared, *range);
    return local_sweep(args, prepared);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "bcisim: sweep failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
}

}  // namespace bcisim::cli
