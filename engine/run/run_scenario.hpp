#pragma once
// The run driver: executes a loaded scenario's experiment and writes its output directory
// (scenario.resolved.yaml, metrics.json, events.jsonl, trials.csv, optional trace.csv) through a
// staging directory, so an interrupted run never leaves output that looks complete.
#include <filesystem>

#include "engine/run/experiment_output.hpp"
#include "engine/run/output_directory.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// Runs the scenario's experiment. Large files that an experiment streams (EDF recordings) go
// into `files` when given; without it they are not written (in-process tests).
ExperimentOutput execute(const scenario::Scenario& scenario, OutputDirectory* files = nullptr, const Progress& progress = {});

// Writes the output files of a finished experiment into `dir` and commits it (replacing an
// earlier run there).
void write_output_directory(const scenario::Scenario& scenario, const ExperimentOutput& output, OutputDirectory& dir);

// execute() + write_output_directory() into out_dir; returns the experiment's output.
ExperimentOutput run_to_directory(const scenario::Scenario& scenario, const std::filesystem::path& out_dir,
                                  const Progress& progress = {});

}  // namespace bcisim::run
