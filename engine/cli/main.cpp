// bcisim: the command-line front end (DESIGN.md, "Programs and files").
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "engine/cli/child_process.hpp"
#include "engine/cli/commands.hpp"
#include "engine/run/build_info.hpp"

namespace {

// CLI11's PositiveNumber and Range let "nan" through (every comparison with NaN is false).
const CLI::Validator kFinite(
    [](std::string& text) {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::string("expected a finite number, got " + text);
      return std::string();
    },
    "FINITE");

// A file the command will write: its folder must exist before any work starts.
const CLI::Validator kWritableFileFolder(
    [](std::string& text) {
      const std::filesystem::path folder = std::filesystem::path(text).parent_path();
      std::error_code ec;
      if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) return "the folder " + folder.string() + " does not exist";
      if (std::filesystem::is_directory(text, ec)) return text + " is a directory, expected a file name";
      return std::string();
    },
    "FILE");

}  // namespace

// One function over 100 lines on purpose: it is the CLI's declaration, one block per subcommand in
// the order `bcisim --help` lists them, and the dispatch; each command's work is in its own file.
int main(int argc, char** argv) {
  using namespace bcisim::cli;
  die_with_parent();
  CLI::App app{"bcisim: deterministic discrete-event testbed for hybrid BCIs driving robot arms"};
  app.name("bcisim");
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows each option's default
  app.set_version_flag("--version", "bcisim " + bcisim::run::bcisim_version() + " (git " + bcisim::run::bcisim_revision() + ")",
                       "Print the version and the git revision bcisim was built from");

  // run, and the commands bound to one experiment (synth, evaluate), take the same arguments.
  auto add_run_command = [&app](const char* name, const char* help, RunArgs& args) {
    auto* cmd = app.add_subcommand(name, help);
    cmd->add_option("file", args.scenario_file, "Scenario file (YAML)")->required();
    cmd->add_option("--set", args.set_overrides, "Override a key: --set key.path=value (repeatable)");
    cmd->add_option("--out", args.out_dir, "Output directory (default: results/<scenario name>); an earlier run there is replaced");
    cmd->add_flag("--force", args.force, "Replace --out even when it holds something else than an earlier run");
    cmd->add_option("-j,--jobs", args.jobs, "Threads for independent subjects (0: the machine's cores); the output does not depend on it")
        ->check(CLI::Range(0, 1024));
    return cmd;
  };
  RunArgs run_args;
  auto* run = add_run_command("run", "Run a scenario file and write its output directory", run_args);

  RunArgs synth_args;
  synth_args.accepted_experiments = {bcisim::scenario::Experiment::kSynth, bcisim::scenario::Experiment::kHa2021Synth,
                                     bcisim::scenario::Experiment::kBhattacharyyaSynth};
  synth_args.command = "synth";
  auto* synth = add_run_command(
      "synth", "Run a scripted protocol (experiment: rakshit2020/synth, ha2021/synth or bhattacharyya/synth) without decoder or robot: EDF+ per subject (per session), events.jsonl", synth_args);

  RunArgs evaluate_args;
  evaluate_args.accepted_experiments = {bcisim::scenario::Experiment::kDecoders, bcisim::scenario::Experiment::kHa2021Offline,
                                        bcisim::scenario::Experiment::kBhattacharyyaOffline, bcisim::scenario::Experiment::kRealismBenchmarks};
  evaluate_args.command = "evaluate";
  auto* evaluate =
      add_run_command("evaluate", "Evaluate decoders offline (experiment: rakshit2020/decoders: Tables IV, V, VIII, XIV-XVI; ha2021/offline: Tables 1, 2; bhattacharyya/offline: Table 2; realism/benchmarks: the simulated brain against public real-data figures)", evaluate_args);

  std::filesystem::path subjects_file;
  std::vector<std::string> subjects_sets;
  auto* subjects = app.add_subcommand("subjects", "Print the profiles of a scenario's simulated subjects");
  subjects->add_option("file", subjects_file, "Scenario file (YAML)")->required();
  subjects->add_option("--set", subjects_sets, "Override a key: --set key.path=value (repeatable)");

  std::filesystem::path validate_file;
  std::vector<std::string> validate_sets;
  auto* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("file", validate_file, "Scenario file (YAML)")->required();
  validate->add_option("--set", validate_sets, "Override a key: --set key.path=value (repeatable)");

  SweepArgs sweep_args;
  auto* sweep = app.add_subcommand("sweep", "Run a scenario at every point of a parameter grid; DIR/sweep.csv, one row per point");
  sweep->add_option("file", sweep_args.scenario_file, "Scenario file (YAML); not with --collect, optional with --point (the plan in DIR)");
  sweep->add_option("--grid", sweep_args.grid, "Values of one key: --grid key.path=v1,v2,... (repeatable; the first varies slowest; "
                    "default: the scenario's sweep.grid)");
  sweep->add_option("--set", sweep_args.set_overrides, "Override a key for every point: --set key.path=value (repeatable)");
  sweep->add_option("--metrics", sweep_args.metrics,
                    "metrics.json key (prefix) whose numeric leaves become sweep.csv columns (repeatable; default: the scenario's sweep.metrics, control unless set)");
  sweep->add_option("--out", sweep_args.out_dir, "Sweep directory: points/, logs/, sweep.csv, sweep.json (required but with --collect)");
  sweep->add_option("-j,--jobs", sweep_args.jobs, "Points run at once, each in its own process")->check(CLI::Range(1, 1024));
  sweep->add_flag("--force", sweep_args.force,
                  "Recompute points whose directory is already complete; use --out even when it holds something else than a sweep");
  // One point at a time, for Slurm job arrays and GNU parallel (README "Sweeps on a cluster").
  sweep->add_flag("--plan", sweep_args.plan, "Write DIR/sweep.json and DIR/points.txt (index, bcisim run command per point); run nothing");
  auto* one_point = sweep->add_option("--point", sweep_args.points, "Run only point N (0-based) of the plan in DIR, unless complete");
  auto* some_points = sweep->add_option("--points", sweep_args.points, "Run only points A-B (0-based, inclusive) of the plan in DIR");
  one_point->excludes(some_points);
  sweep->add_option("--collect", sweep_args.collect_dir,
                    "Check that every point of the sweep in DIR is complete and write DIR/sweep.csv and sweep.json as a local sweep does");

  CacheWarmArgs warm_args;
  auto* cache = app.add_subcommand("cache", "The calibration cache ($BCISIM_CACHE_DIR, default results/.calibration_cache)");
  cache->require_subcommand(1);
  auto* warm = cache->add_subcommand("warm", "Calibrate every subject a scenario or its sweep grid needs into the cache, each once");
  warm->add_option("file", warm_args.scenario_file, "Scenario file (YAML)")->required();
  warm->add_option("--grid", warm_args.grid, "As bcisim sweep --grid (default: the scenario's sweep.grid)");
  warm->add_option("--set", warm_args.set_overrides, "Override a key: --set key.path=value (repeatable)");
  warm->add_option("-j,--jobs", warm_args.jobs, "Subjects calibrated at once (threads; default: the machine's cores)")->check(CLI::Range(1, 1024));

  RegressArgs regress_args;
  auto* regress = app.add_subcommand("regress",
                                     "Run the regression suite and compare every figure with its committed baseline (exit 1 on a regression)");
  regress->add_option("suite", regress_args.suite_dir, "Folder of the suite's scenario files (default: scenarios/regression)");
  regress->add_option("--baselines", regress_args.baselines_dir, "Baselines folder (default: results/baselines)");
  regress->add_option("--tolerances", regress_args.tolerances_file, "Comparison rules (default: <baselines>/tolerances.yaml)");
  regress->add_option("--out", regress_args.out_dir, "Runs, logs and reports: report.md, junit.xml, regress.json (default: results/regress)");
  regress->add_option("-j,--jobs", regress_args.jobs, "Scenarios run at once, each in its own process")->check(CLI::Range(1, 1024));
  regress->add_option("--set", regress_args.set_overrides, "Override a key in every scenario (what-if against the baselines; repeatable)");
  regress->add_option("--only", regress_args.only, "Run only this scenario of the suite (file name without .yaml; repeatable)");
  regress->add_flag("--update", regress_args.update, "Rewrite the baselines from these runs (needs --reason)");
  regress->add_option("--reason", regress_args.reason, "Why the baselines change: the line added to <baselines>/CHANGES.md");
  regress->add_flag("--all", regress_args.show_all, "List the equal values too");
  regress->add_flag("--force", regress_args.force, "Use --out even when it holds something else than an earlier regress");

  auto* schema = app.add_subcommand("schema", "Print every scenario key as markdown (scenarios/README.md)");

  auto* analyze = app.add_subcommand("analyze", "Linear analysis of the Section IV loop (Rakshit 2020)");
  analyze->require_subcommand(1);
  RootLocusArgs rl;
  auto* root_locus = analyze->add_subcommand("root-locus", "Stability margin on K of G1(s)G2(s) and its root locus");
  root_locus->add_option("--lambda", rl.lambda_per_s, "Decay factor lambda, 1/s (eq. 11)")->check(kFinite & CLI::PositiveNumber);
  root_locus->add_option("--dt", rl.delta_t_s, "Delta T, s (eq. 14-17)")->check(kFinite & CLI::PositiveNumber);
  root_locus->add_option("--coefficients", rl.coefficients, "exact (Table I) or rounded_eq20 (eq. 20 as printed)")
      ->check(CLI::IsMember({"exact", "rounded_eq20"}));
  root_locus->add_option("--k-max", rl.k_max, "Largest gain of the written locus")->check(kFinite & CLI::PositiveNumber);
  root_locus->add_option("--points", rl.points, "Gains sampled in [0, k-max]")->check(CLI::Range(2, 1000000));
  root_locus->add_option("--csv", rl.csv_path, "Write the locus (gain,branch,real,imag) and a .features.json sidecar")->check(kWritableFileFolder);

  StepArgs st;
  auto* step = analyze->add_subcommand("step", "Step metrics of the linear closed loop K G1 G2 / (1 + K G1 G2)");
  step->add_option("--K", st.gain, "Controller gain K = v0")->check(kFinite & CLI::PositiveNumber)->required();
  step->add_option("--lambda", st.lambda_per_s, "Decay factor lambda, 1/s")->check(kFinite & CLI::PositiveNumber)->required();
  step->add_option("--dt", st.delta_t_s, "Delta T, s")->check(kFinite & CLI::PositiveNumber);
  step->add_option("--coefficients", st.coefficients, "exact or rounded_eq20")->check(CLI::IsMember({"exact", "rounded_eq20"}));
  step->add_option("--duration", st.duration_s, "Length of the response, s")->check(kFinite & CLI::Range(1e-6, 1e5));
  step->add_option("--sample", st.dt_s, "Sampling interval, s")->check(kFinite & CLI::Range(1e-7, 1.0));

  if (argc == 1) {
    // Bare `bcisim`: what it can do, not only that a subcommand is required.
    std::cout << app.help();
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "bcisim: " << e.what() << "\n";
    return kExitBadInput;
  }

  if (*run) return run_command(run_args);
  if (*synth) return run_command(synth_args);
  if (*evaluate) return run_command(evaluate_args);
  if (*subjects) return subjects_command(subjects_file, subjects_sets);
  if (*validate) return validate_command(validate_file, validate_sets);
  if (*sweep) return sweep_command(sweep_args);
  if (*warm) return cache_warm_command(warm_args);
  if (*regress) return regress_command(regress_args);
  if (*schema) return schema_command();
  if (*root_locus) return analyze_root_locus_command(rl);
  if (*step) return analyze_step_command(st);
  return kExitBadInput;
}
