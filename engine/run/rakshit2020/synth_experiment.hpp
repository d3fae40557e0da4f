#pragma once
// The synth experiment (scenarios/rakshit2020_calibration.yaml): each subject's simulated EEG
// while they follow the calibration protocol of Rakshit 2020 Section V.B, without any decoder or
// robot. Writes one EDF+ recording per subject (s<index>/eeg.edf, with an annotation for every
// cue, ERP and blink) and the shared events.jsonl.
#include "engine/run/experiment_output.hpp"
#include "engine/run/output_directory.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// `files` receives the EDF recordings; nullptr runs without writing them (tests).
ExperimentOutput run_synth(const scenario::Scenario& scenario, OutputDirectory* files, const Progress& progress = {});

}  // namespace bcisim::run
