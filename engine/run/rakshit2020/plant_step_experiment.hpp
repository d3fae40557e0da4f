#pragma once
// The plant_step experiment (scenarios/rakshit2020_plant.yaml): the Table I motor at rest, an
// armature voltage step, the response integrated by CVODE in 1 ms communication steps by the event
// kernel; then the linear analysis of Section IV (margin on K, linear closed-loop step metrics).
#include "engine/run/experiment_output.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

ExperimentOutput run_plant_step(const scenario::Scenario& scenario);

}  // namespace bcisim::run
