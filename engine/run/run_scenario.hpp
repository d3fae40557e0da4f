#pragma once
// The run driver: executes a loaded scenario's experiment and writes its output directory
// (scenario.resolved.yaml, metrics.json, events.jsonl, trials.csv, optional trace.csv) through a
// staging directory, so an interrupted run never leaves output that looks complete.
//
// The driver knows no experiment: each published system registers its own (e.g.
// engine/run/rakshit2020/experiments.hpp) into an ExperimentRegistry, and the bcisim executable
// assembles the registry of every system (engine/cli/experiments.cpp). Adding a system adds a
// folder and one line there, not a case to a switch here.
#include <filesystem>
#include <functional>
#include <map>

#include "engine/run/experiment_output.hpp"
#include "engine/run/output_directory.hpp"
#include "engine/run/progress.hpp"
#include "engine/run/resource_estimate.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// One experiment: the scenario in, the output out. Large files that an experiment streams (EDF
// recordings) go into `files` when given; without it they are not written (in-process tests).
using ExperimentFunction = std::function<ExperimentOutput(const scenario::Scenario&, OutputDirectory* files, const Progress&)>;

class ExperimentRegistry {
 public:
  // Throws std::logic_error when the experiment is registered already.
  void add(scenario::Experiment experiment, ExperimentFunction run);
  // nullptr when no system registered it.
  const ExperimentFunction* find(scenario::Experiment experiment) const;

 private:
  std::map<scenario::Experiment, ExperimentFunction> experiments_;
};

// Runs the scenario's experiment (std::logic_error if the registry does not have it).
ExperimentOutput execute(const ExperimentRegistry& registry, const scenario::Scenario& scenario, OutputDirectory* files = nullptr,
                         const Progress& progress = {});

// Writes the output files of a finished experiment into `dir` and commits it (replacing an
// earlier run there).
void write_output_directory(const scenario::Scenario& scenario, const ExperimentOutput& output, OutputDirectory& dir);

// execute() + write_output_directory() into out_dir; returns the experiment's output. First, a
// scenario whose estimated files or memory exceed what the machine has is refused
// (scenario::ScenarioError, resource_estimate.hpp) before anything is written; `locate` places
// that error at the driving key's file:line:col (locate_keys_in), else at the scenario's name.
ExperimentOutput run_to_directory(const ExperimentRegistry& registry, const scenario::Scenario& scenario,
                                  const std::filesystem::path& out_dir, const Progress& progress = {}, const KeyLocator& locate = {});

}  // namespace bcisim::run
