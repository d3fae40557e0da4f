#pragma once
// The run driver: executes a loaded scenario's experiment and writes its output directory
// (scenario.resolved.yaml, metrics.json, events.jsonl, trials.csv, optional trace.csv) through a
// staging directory, so an interrupted run never leaves output that looks complete.
#include <filesystem>

#include "engine/run/experiment_output.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// Runs the scenario's experiment in memory.
ExperimentOutput execute(const scenario::Scenario& scenario);

// Writes the output files of a finished experiment to out_dir (replacing an earlier run there).
void write_output_directory(const scenario::Scenario& scenario, const ExperimentOutput& output,
                            const std::filesystem::path& out_dir);

}  // namespace bcisim::run
