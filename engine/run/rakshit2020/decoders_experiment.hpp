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
//
// A subject on which a family's evaluation throws (a singular covariance in CSP or LDA, too few
// usable epochs) fails for that family with its reason, and the evaluation goes on (issue 17):
// the family's means, Friedman test and tables are over the subjects it was evaluated on (null
// when none), its per_subject entry is {subject, failed: reason}, and metrics.json has
// "subjects_failed" at the top and in the family (engine/run/subject_failures.hpp).
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

ExperimentOutput run_decoders_evaluation(const scenario::Scenario& scenario, const Progress& progress = {});
// The same, with `fault` applied to each subject's calibration recording before any decoder
// sees it (tests: a duplicated channel, a NaN; no scenario key reaches it).
ExperimentOutput run_decoders_evaluation(const scenario::Scenario& scenario, const Progress& progress, const CalibrationRecordingFault& fault);

}  // namespace bcisim::run
