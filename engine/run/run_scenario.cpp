#include "engine/run/run_scenario.hpp"

#include <sstream>

#include "engine/run/build_info.hpp"
#include "engine/run/output_directory.hpp"
#include "engine/run/closed_loop_experiment.hpp"
#include "engine/run/decoders_experiment.hpp"
#include "engine/run/plant_step_experiment.hpp"
#include "engine/run/synth_experiment.hpp"
#include "engine/scenario/scenario.hpp"

namespace bcisim::run {

ExperimentOutput execute(const scenario::Scenario& sc, OutputDirectory* files, const Progress& progress) {
  switch (sc.experiment) {
    case scenario::Experiment::kPlantStep: return run_plant_step(sc);
    case scenario::Experiment::kSynth: return run_synth(sc, files, progress);
    case scenario::Experiment::kDecoders: return run_decoders_evaluation(sc, progress);
    case scenario::Experiment::kClosedLoop: return run_closed_loop(sc, progress);
  }
  throw std::logic_error("unhandled experiment");
}

ExperimentOutput run_to_directory(const scenario::Scenario& sc, const std::filesystem::path& out_dir, const Progress& progress) {
  OutputDirectory dir(out_dir);
  ExperimentOutput output = execute(sc, &dir, progress);
  write_output_directory(sc, output, dir);
  return output;
}

void write_output_directory(const scenario::Scenario& sc, const ExperimentOutput& output, OutputDirectory& dir) {
  dir.write_file("scenario.resolved.yaml", scenario::resolved_yaml(sc));
  std::ostringstream events;
  output.events.write_jsonl(events);
  dir.write_file("events.jsonl", events.str());
  dir.write_file("trials.csv", output.trials_csv);
  if (output.trace_csv) dir.write_file("trace.csv", *output.trace_csv);
  for (const auto& [name, bytes] : output.extra_files) dir.write_file(name, bytes);
  // metrics.json last: its presence in the staging directory means every other file is there.
  // It starts with the bcisim that wrote it (build_info.hpp).
  nlohmann::ordered_json metrics;
  metrics["bcisim"] = {{"version", bcisim_version()}, {"revision", bcisim_revision()}};
  for (const auto& [key, value] : output.metrics.items()) metrics[key] = value;
  dir.write_file("metrics.json", metrics.dump(2) + "\n");
  dir.commit();
}

}  // namespace bcisim::run
