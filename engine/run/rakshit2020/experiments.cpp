#include "engine/run/rakshit2020/experiments.hpp"

#include "engine/run/rakshit2020/closed_loop_experiment.hpp"
#include "engine/run/rakshit2020/decoders_experiment.hpp"
#include "engine/run/rakshit2020/plant_step_experiment.hpp"
#include "engine/run/rakshit2020/synth_experiment.hpp"

namespace bcisim::run {

void add_rakshit2020_experiments(ExperimentRegistry& registry) {
  using scenario::Experiment;
  registry.add(Experiment::kPlantStep, [](const scenario::Scenario& sc, OutputDirectory*, const Progress&) { return run_plant_step(sc); });
  registry.add(Experiment::kSynth, [](const scenario::Scenario& sc, OutputDirectory* files, const Progress& p) { return run_synth(sc, files, p); });
  registry.add(Experiment::kDecoders,
               [](const scenario::Scenario& sc, OutputDirectory*, const Progress& p) { return run_decoders_evaluation(sc, p); });
  registry.add(Experiment::kClosedLoop, [](const scenario::Scenario& sc, OutputDirectory*, const Progress& p) { return run_closed_loop(sc, p); });
}

ExperimentRegistry rakshit2020_experiments() {
  ExperimentRegistry registry;
  add_rakshit2020_experiments(registry);
  return registry;
}

}  // namespace bcisim::run
