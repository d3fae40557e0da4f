#pragma once
// The scenario's `arm` and `plant` sections -> the driven arm of models/arm (jaco_ode: the
// CVODE motors geared to the ODE Jaco; none: the motors alone). A URDF or option the arm library
// refuses is bad input: scenario::ScenarioError naming the `arm` key.
#include <memory>

#include "engine/scenario/scenario_config.hpp"
#include "models/arm/arm_options.hpp"
#include "models/arm/arm_plant.hpp"

namespace bcisim::run {

arm::ArmOptions to_arm_options(const scenario::Scenario& scenario);

// Throws std::runtime_error with the arm library's reason when the arm cannot be built.
std::unique_ptr<arm::ArmPlant> make_closed_loop_arm(const scenario::Scenario& scenario);
std::unique_ptr<arm::ArmPlant> make_closed_loop_arm(const arm::ArmOptions& options);

}  // namespace bcisim::run
