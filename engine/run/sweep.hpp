#pragma once
// Parameter sweeps (DESIGN.md, "Programs and files": sweeps are many independent runs, each
// point's result is its own directory, so a killed sweep resumes where it stopped).
//
// `bcisim sweep FILE --grid key=v1,v2 [--grid ...] [--set ...] --out DIR` runs FILE once per
// combination of the grid values (cartesian product, the first --grid varies slowest). A point is
// an ordinary run of FILE with the user's --set options followed by one `key=value` per grid
// axis, so a grid value overrides a --set of the same key. This file holds everything about a
// sweep except starting processes (engine/cli does that): the grid, the points and their
// directories, and the summary files.
//
// Layout of DIR:
//   DIR/points/<NNN>_<key>=<value>_.../   one complete run directory per point (written by
//                                         `bcisim run`, through <name>.partial and a rename)
//   DIR/logs/<NNN>_....log                what that run printed (stdout and stderr)
//   DIR/sweep.csv, DIR/sweep.json         written (temporary name, then rename) when every point
//                                         is done; removed when a sweep starts
// The directory name is for people (values sanitised, length capped); sweep.json maps each
// point to its directory and its values, and each point's scenario.resolved.yaml holds them too.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace bcisim::run {

// One --grid option "key.path=v1,v2,...". Values are YAML texts as given (split on commas outside
// brackets, braces and quotes, so `--grid x=[1, 2],[3]` has two list values).
struct GridAxis {
  std::string key;                  // "analysis.lambda"
  std::vector<std::string> values;  // "0.25", "0.5", ...
  std::vector<int> value_columns;   // 1-based column of each value in the option text
  int option_index = 0;             // 1-based, among the --grid options (errors: "--grid[N]")
};

// Parses the --grid options (in command-line order). Throws scenario::ScenarioError located at
// "--grid[N]:1:col", as --set does: no '=', an empty key or key segment, no value, an empty value
// between commas, the same key in two --grid options, the same value twice in one.
std::vector<GridAxis> parse_grid(const std::vector<std::string>& options);

struct SweepPoint {
  std::size_t index = 0;                  // 0-based, in product order
  std::vector<std::size_t> value_index;   // per axis, into GridAxis::values
  std::string dir_name;                   // "003_analysis.lambda=1_analysis.gain=2"
  std::vector<std::string> set_overrides; // the user's --set, then key=value per axis
  std::string resolved_yaml;              // the point's scenario.resolved.yaml, as it must be
};

struct SweepPlan {
  std::filesystem::path scenario_file;
  std::vector<std::string> user_overrides;
  std::vector<GridAxis> axes;
  std::vector<SweepPoint> points;

  const std::string& value(const SweepPoint& p, std::size_t axis) const { return axes[axis].values[p.value_index[axis]]; }
};

// Parses the grid, expands it and loads (validates) every point's scenario, so that bad input is
// found before anything is written. Throws scenario::ScenarioError; an error in a grid value is
// reported at its --grid option and column, an error in a user --set at "--set[N]" as usual.
SweepPlan plan_sweep(const std::filesystem::path& scenario_file, const std::vector<std::string>& user_overrides,
                     const std::vector<std::string>& grid_options);

// The same in two steps, for a worker that runs only some points (issue 18): expand_grid gives
// every point's index, values and directory without loading any scenario (resolved_yaml empty),
// so that one task of a 10 000-point array job does not load 10 000 scenarios; load_points then
// loads (validates) the points [first, last] (0-based, inclusive; all when nullopt). Both throw as
// plan_sweep.
struct PointRange {
  std::size_t first = 0;
  std::size_t last = 0;
};
SweepPlan expand_grid(const std::filesystem::path& scenario_file, const std::vector<std::string>& user_overrides,
                      const std::vector<std::string>& grid_options);
void load_points(SweepPlan& plan, std::optional<PointRange> selected = std::nullopt);

// What a sweep was asked (issue 18: the sweep run one point at a time by Slurm or GNU parallel):
// everything --plan, --point and --collect need to rebuild the same plan. It is read back from
// DIR/sweep.json, which --plan writes with every point "planned" and a sweep writes when done.
struct SweepRequest {
  std::filesystem::path scenario_file;      // as given on the command line (sweep.json's "scenario")
  std::vector<std::string> user_overrides;  // the user's --set
  std::vector<std::string> grid_options;    // "key=v1,v2,...", rebuilt from sweep.json's grid
  std::vector<std::string> metrics;         // the metric prefixes of sweep.csv
  // Where a relative scenario_file is found: the folder --plan ran in (only a planned
  // sweep.json records it; empty: the current folder).
  std::filesystem::path working_directory;
};
// Reads DIR/sweep.json. Throws scenario::ScenarioError located in that file (a JSON error at
// its line and column; a missing or mistyped key at 1:1 with the key's name).
SweepRequest read_sweep_request(const std::filesystem::path& sweep_json_file);
// The scenario file to load for `request`: scenario_file, under working_directory if relative.
std::filesystem::path scenario_to_load(const SweepRequest& request);

// DIR/sweep.json as --plan writes it: sweep_json's layout with every point's status "planned",
// the summary {"points": N, "planned": N} and the planning folder ("working_directory").
std::string planned_sweep_json(const SweepPlan& plan, const std::vector<std::string>& metric_prefixes,
                               const std::filesystem::path& working_directory);

// The arguments of the `bcisim run` child that computes `point` into point_dir(sweep_dir, point)
// (after the executable): what a sweep starts for the point and what DIR/points.txt lists.
std::vector<std::string> point_run_arguments(const std::filesystem::path& scenario_file, const SweepPoint& point,
                                             const std::filesystem::path& sweep_dir);
// DIR/points.txt: one line per point, "<index>\t<the point's bcisim run command>", the command
// a POSIX shell runs as it is (words single-quoted where needed), with absolute paths.
std::string points_txt(const SweepPlan& plan, const std::filesystem::path& executable, const std::filesystem::path& scenario_file,
                       const std::filesystem::path& sweep_dir);
// A word as a POSIX shell reads it back: as is when it holds only [A-Za-z0-9_./=:,+%@-], else in single quotes.
std::string shell_quoted(std::string_view word);

// Why a point run by `bcisim sweep --point` failed, kept for --collect: DIR/logs/<dir>.failed
// holds the reason (one line), written when the point fails and removed when it succeeds.
std::filesystem::path point_failure_file(const std::filesystem::path& sweep_dir, const SweepPoint& point);

// The `key=value` text of the point's value on one axis, as given to `bcisim run --set`.
std::string grid_override(const GridAxis& axis, std::size_t value_index);

std::filesystem::path point_dir(const std::filesystem::path& sweep_dir, const SweepPoint& point);
std::filesystem::path point_log(const std::filesystem::path& sweep_dir, const SweepPoint& point);

enum class PointState {
  kMissing,   // no complete directory: run it
  kComplete,  // metrics.json and the expected scenario.resolved.yaml: skip it
  kStale,     // complete, but for another scenario (FILE or --set changed since): run it again
};
PointState point_state(const std::filesystem::path& sweep_dir, const SweepPoint& point);

// What became of one point. `failure` is the reason, empty when the run succeeded.
struct PointOutcome {
  bool ok = false;
  std::string failure;
};

// The numeric and boolean leaves of `metrics` under each dotted prefix ("control",
// "analysis.linear_step", or a leaf "analysis.stability_margin_gain"), flattened with dots, as
// (key, value text) sorted by key. Prefixes match whole key segments; arrays and strings are
// left out. Numbers keep metrics.json's shortest round-trip text; booleans are true/false.
std::vector<std::pair<std::string, std::string>> select_metrics(const nlohmann::json& metrics,
                                                                const std::vector<std::string>& prefixes);

// The sweep's table: one row per point, columns = grid keys (in --grid order), the selected
// metrics (the union over the points, sorted; one named like a grid key is left out), then "status" ("ok" or "failed: reason"; a failed
// point's metric cells are empty). Reads each successful point's metrics.json.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t first_metric_column = 0;
  std::size_t metric_columns = 0;
  std::vector<PointOutcome> outcomes;  // the given outcomes, a point whose metrics.json is unreadable marked failed
};
SweepTable sweep_table(const SweepPlan& plan, const std::filesystem::path& sweep_dir, const std::vector<PointOutcome>& outcomes,
                       const std::vector<std::string>& metric_prefixes);

std::string to_csv(const SweepTable& table);  // RFC 4180 quoting, "\n" line ends
// sweep.json: the scenario file, the user's --set, the grid, the metric prefixes and, per point,
// its index, directory (relative to the sweep directory), values and status. Nothing in it
// depends on -j, on which points were resumed, or on the clock.
std::string sweep_json(const SweepPlan& plan, const SweepTable& table, const std::vector<std::string>& metric_prefixes);

// Writes `path` through "<path>.tmp" and a rename, so a reader never sees half a file.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace bcisim::run
