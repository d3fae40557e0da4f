#pragma once
// The decoders experiment (`bcisim evaluate`, scenarios/rakshit2020_decoders.yaml): each
// subject's calibration session is simulated, the decoders of Rakshit 2020 Section III are
// trained and tested on it offline as in Section V.E (instance blocks, and k-fold), and the
// paper's tables are reproduced: IV (CSP variants), V (per subject CA +- SD, TPR, FPR, kappa,
// time), XIV-XVI (classifiers ranked per subject) and VIII (Friedman chi-square).
//
// "Time (s)" is each decoder's MODELLED processing time (the simulation's, not a wall-clock
// measurement: a run never reads a clock); training time is measured by the decoder benchmarks
// in tests/bench instead.
#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

ExperimentOutput run_decoders_evaluation(const scenario::Scenario& scenario, const Progress& progress = {});

}  // namespace bcisim::run
