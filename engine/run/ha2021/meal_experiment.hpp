#pragma once
// The `ha2021/meal` experiment (Ha 2021 Section 3.2, with Section 4's real-time EMG rule): each
// subject eats meal.meals meals through the hybrid BCI (meal_trial.hpp), his detectors calibrated
// on his simulated offline session at the online rate, or their oracle twins (online.source).
// metrics.json: meals completed, wrong food served, false activations per minute of listening (a
// triple-blink detection that started a meal without a triple blink of his in its window), the
// time per meal cycle (EB detected -> ready again) and its parts (waiting, selecting, grabbing,
// feeding, eating, returning), the spoon's distance from the mouth point, the motors' electrical
// energy; per subject and in total. trials.csv: one row per meal.
#include <cstdint>
#include <functional>

#include "engine/run/experiment_output.hpp"
#include "engine/run/ha2021/meal_trial.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run::ha2021 {

ExperimentOutput run_meal(const scenario::Scenario& scenario, const Progress& progress = {});
// The same with faults injected into each subject's session (tests: a NaN in the EEG; no scenario
// key reaches them): `faults(subject)`.
ExperimentOutput run_meal(const scenario::Scenario& scenario, const Progress& progress, const std::function<MealFaults(std::uint64_t subject)>& faults);

}  // namespace bcisim::run::ha2021
