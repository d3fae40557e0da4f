#pragma once
// The `ha2021/offline` experiment (Ha 2021 Section 3.1, Tables 1 and 2): each subject's simulated
// offline session, the three detectors run on it as Section 2.1.4 does.
//   EB:    accuracy = triple blinks detected in the 30 blink windows; thresholds calibrated
//          leave-one-trial-out (the five windows of the trial under test are never seen).
//   SSVEP: accuracy of EMSI on the gaze windows (training-free), for Table 1's four conditions
//          (Oz and the detector's channels, each epoch length), ITR of Appendix A with the epoch
//          as the time per selection; MSI and CCA beside it on the same windows.
//   EMG:   accuracy = chewing detected in the 30 chew windows (leave-one-trial-out thresholds).
//   FPR:   EB and EMG detectors slid over the whole session (offline.fpr_hop); detections whose
//          window overlaps no cued window of their kind, overlapping ones counting once, per
//          minute of the session.
// metrics.json keys eb, ssvep, emg carry accuracy_pct, per-subject values, fpr_per_min (EB, EMG),
// itr_bits_per_min (SSVEP) and the paper's figures beside them.
//
// A subject whose evaluation throws (issue 17, numerical faults: a recording that is not finite,
// a detector that cannot be calibrated on it) fails alone, with its reason, and the next subject
// is evaluated (the convention of engine/run/subject_failures.hpp): it is left out of every mean
// (a mean over no subject is null) and of found_by_cwt_fallback, spontaneous_blinks and
// session_min; its per_subject_* entries are null; it has no rows in trials.csv. Only then
// metrics.json has "subjects_failed", the event log an ("evaluation", "failure") event per failed
// subject and the summary a "failed: subject k: reason" line each.
#include <cstdint>
#include <functional>

#include "engine/run/experiment_output.hpp"
#include "engine/run/ha2021/offline_session.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run::ha2021 {

ExperimentOutput run_offline_evaluation(const scenario::Scenario& scenario, const Progress& progress = {});

// The test hook of issue 17: `fault` (when set) changes subject `subject`'s recording before any
// detector sees it, for faults no scenario can reach (a NaN, a duplicated channel).
using OfflineRecordingFault = std::function<void(std::uint64_t subject, OfflineRecording& recording)>;
ExperimentOutput run_offline_evaluation(const scenario::Scenario& scenario, const Progress& progress, const OfflineRecordingFault& fault);

}  // namespace bcisim::run::ha2021
