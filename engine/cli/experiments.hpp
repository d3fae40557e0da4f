#pragma once
// Every experiment the bcisim executable runs: the registry of each published system
// (engine/run/<system>/experiments.hpp). A new system adds one line in experiments.cpp.
#include "engine/run/run_scenario.hpp"

namespace bcisim::cli {

const run::ExperimentRegistry& all_experiments();

}  // namespace bcisim::cli
