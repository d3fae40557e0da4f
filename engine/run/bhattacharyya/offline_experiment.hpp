#pragma once
// `bhattacharyya/offline` (`bcisim evaluate`): paper 3's offline training evaluation (Section 4.1,
// Table 2). Per subject, the three training sessions of Section 3.2 are simulated and
// preprocessed (CAR, elliptic 8-25 Hz, zero-phase offline); every trial gives decoder.window
// windows of imagery (labelled with its movement) and of the blank screen (no movement); each
// window's features (db4 D3/D4 energies of C3, C4) are computed once. Then for every classifier
// of offline.classifiers the two-level one-versus-rest tree is cross-validated with k folds over
// TRIALS (a trial's windows stay together; folds stratified by movement, the same folds for all
// classifiers so that the comparison is paired). Table 2's figure per subject and classifier is
// the accuracy of the final output (side + part) on the imagery windows; beside it the accuracy
// with the rest windows, level 1's, a per-trial majority vote and Cohen's kappa. The Friedman
// test of eq. (14) ranks the classifiers per subject (1 = best).
//
// A subject whose evaluation throws (issue 17, numerical faults: features that are not finite, a
// classifier that cannot be fitted, e.g. LDA's within-class scatter of rank 0) fails alone, with
// its reason, and the next subject is evaluated (engine/run/subject_failures.hpp): it is left out
// of every classifier's mean, SD, kappa and mean rank, and of the Friedman test, whose matrix
// holds only the subjects that were evaluated (its fields are null when none was; one subject is
// ranked as a one-subject scenario is); its per_subject_accuracy_pct entries are null; it has no
// rows in trials.csv. Only then metrics.json has "subjects_failed", the event log an
// ("evaluation", "failure") event per failed subject and the summary a "failed: subject k:
// reason" line each.
#include <cstdint>
#include <functional>

#include "engine/run/bhattacharyya/training_features.hpp"
#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run::bhattacharyya {

ExperimentOutput run_offline_evaluation(const scenario::Scenario& scenario, const Progress& progress = {});

// The test hook of issue 17: `fault` (when set) changes subject `subject`'s training features
// before any classifier sees them, for faults no scenario can reach (a NaN, a dead feature).
using TrainingFeaturesFault = std::function<void(std::uint64_t subject, TrainingFeatures& features)>;
ExperimentOutput run_offline_evaluation(const scenario::Scenario& scenario, const Progress& progress, const TrainingFeaturesFault& fault);

}  // namespace bcisim::run::bhattacharyya
