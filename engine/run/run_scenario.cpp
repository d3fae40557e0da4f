#include "engine/run/run_scenario.hpp"

#include <sstream>
#include <stdexcept>

#include "engine/run/build_info.hpp"
#include "engine/run/output_directory.hpp"
#include "engine/run/parallel.hpp"
#include "engine/scenario/scenario.hpp"

namespace bcisim::run {

void ExperimentRegistry::add(scenario::Experiment experiment, ExperimentFunction run) {
  if (!experiments_.emplace(experiment, std::move(run)).second) throw std::logic_error("experiment registered twice");
}

const ExperimentFunction* ExperimentRegistry::find(scenario::Experiment experiment) const {
  const auto it = experiments_.find(experiment);
  return it == experiments_.end() ? nullptr : &it->second;
}

ExperimentOutput execute(const ExperimentRegistry& registry, const scenario::Scenario& sc, OutputDirectory* files, const Progress& progress) {
  const ExperimentFunction* run = registry.find(sc.experiment);
  if (run == nullptr) throw std::logic_error("no system registered this scenario's experiment");
  return (*run)(sc, files, progress);
}

ExperimentOutput run_to_directory(const ExperimentRegistry& registry, const scenario::Scenario& sc, const std::filesystem::path& out_dir,
                                  const Progress& progress, const KeyLocator& locate) {
  // Before the staging directory exists: a run too large for the disk or the memory leaves nothing.
  check_resources(sc, estimate_resources(sc, worker_threads()), resource_limits(out_dir), locate);
  OutputDirectory dir(out_dir);
  ExperimentOutput output = execute(registry, sc, &dir, progress);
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
