#pragma once
// The bcisim subcommands. Each returns the process exit code: 0 success, 1 the run failed,
// 2 bad input (the message names file:line:col and the key).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/run/output_directory.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

struct RunArgs {
  std::filesystem::path scenario_file;
  std::vector<std::string> set_overrides;
  std::optional<std::filesystem::path> out_dir;  // default: results/<scenario name>
  bool force = false;  // replace whatever is at out_dir (default: only an earlier run)
  // Set by commands bound to a kind of experiment (`synth`: each system's synth experiment):
  // another experiment is bad input.
  std::vector<scenario::Experiment> accepted_experiments;
  std::string command = "run";  // as typed: run, synth, evaluate
  int jobs = 0;  // threads for independent subjects (run::parallel_for); 0: the machine's cores
};
int run_command(const RunArgs& args);
int validate_command(const std::filesystem::path& scenario_file, const std::vector<std::string>& set_overrides);
int schema_command();
// Prints the profiles of the scenario's subjects (eeg_synth population), one column per subject.
int subjects_command(const std::filesystem::path& scenario_file, const std::vector<std::string>& set_overrides);

// bcisim sweep: every combination of the --grid values is one `bcisim run` of the scenario
// (engine/run/sweep.hpp has the layout of out_dir and the summary files).
struct SweepArgs {
  std::filesystem::path scenario_file;
  std::vector<std::string> set_overrides;  // applied to every point, before its grid values
  std::vector<std::string> grid;           // "key.path=v1,v2,..." per option; the first varies slowest
  std::vector<std::string> metrics;  // metrics.json prefixes of the sweep.csv columns (empty: the scenario's sweep.metrics)
  std::filesystem::path out_dir;
  int jobs = 1;        // points run at once, each in its own process
  bool force = false;  // recompute points whose directory is already complete; use an out_dir that is no sweep's
  // One point at a time, for Slurm job arrays and GNU parallel (issue 18; engine/run/sweep.hpp):
  bool plan = false;                   // --plan: write out_dir/sweep.json and points.txt, run nothing
  std::optional<std::string> points;   // --point N / --points A-B: run only those (the plan in out_dir/sweep.json when no file)
  std::optional<std::filesystem::path> collect_dir;  // --collect DIR: sweep.csv/sweep.json from DIR's complete points
};
int sweep_command(const SweepArgs& args);

// bcisim cache warm: calibrates, into the calibration cache ($BCISIM_CACHE_DIR), every subject's
// decoders that a scenario or each point of its sweep grid needs, once per distinct calibration,
// so that the tasks of an array job read them instead of each calibrating the same subjects.
struct CacheWarmArgs {
  std::filesystem::path scenario_file;
  std::vector<std::string> set_overrides;
  std::vector<std::string> grid;  // default: the scenario's sweep.grid (none: the scenario alone)
  int jobs = 0;                   // calibrations at once (threads); 0: the machine's cores
};
int cache_warm_command(const CacheWarmArgs& args);

// bcisim regress: runs the regression suite (engine/run/regression) as `bcisim run` child
// processes and compares each run with its committed baseline; --update rewrites the baselines.
// Exit 0: no regression (or updated); 1: a regression or a failed run; 2: bad input.
struct RegressArgs {
  std::filesystem::path suite_dir = "scenarios/regression";
  std::filesystem::path baselines_dir = "results/baselines";
  std::optional<std::filesystem::path> tolerances_file;  // default: <baselines>/tolerances.yaml when present
  std::filesystem::path out_dir = "results/regress";
  int jobs = 1;
  std::vector<std::string> set_overrides;  // applied to every scenario (a what-if against the baselines)
  std::vector<std::string> only;           // scenario names (file names without .yaml); empty: all
  bool update = false;
  std::optional<std::string> reason;  // required with --update: the CHANGES.md line
  bool show_all = false;              // list equal values too
  bool force = false;                 // use an out_dir that holds something else than an earlier regress
};

// The --out policy of every command (engine/run/output_directory.hpp): nothing there, an empty
// folder or an earlier output of the same command is fine (a line on stderr says what happens to
// it: `earlier_note`); anything else is refused unless `force`. Returns false (after the
// message naming the path and what is there) when refused: the command exits 2.
bool accept_output_target(const std::filesystem::path& dir, const run::OutputTargetCheck& check, bool force, const char* earlier_note);

int regress_command(const RegressArgs& args);

struct RootLocusArgs {
  double lambda_per_s = 0.5;
  double delta_t_s = 1.0;
  std::string coefficients = "exact";
  double k_max = 10.0;
  int points = 1001;
  std::optional<std::string> csv_path;
};
int analyze_root_locus_command(const RootLocusArgs& args);

struct StepArgs {
  double gain = 1.0;
  double lambda_per_s = 0.5;
  double delta_t_s = 1.0;
  std::string coefficients = "exact";
  double duration_s = 60.0;
  double dt_s = 1e-3;
};
int analyze_step_command(const StepArgs& args);

}  // namespace bcisim::cli
