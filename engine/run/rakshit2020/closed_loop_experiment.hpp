#pragma once
// The `rakshit2020/closed_loop` experiment (Rakshit 2020 Sections II, IV, VII, Tables IX-XI): the
// loop closed through the simulated brain. For each subject, the decoders are calibrated on a
// simulated calibration session (or read from the cache); then, per trial, a simulated person
// moves the arm's links to targets drawn from the trial's random stream:
//
//   person decides on a link (largest remaining error, or the fixed order of the baselines)
//     -> gazes at its LED (7/10/12 Hz, Table II); the SSVEP decoder selects the link
//        (proposed scheme only; the baselines use the fixed order, no SSVEP)
//     -> sees the link highlighted, imagines the direction (RHMI clockwise, LHMI counter-
//        clockwise, Table III); the MI decoder's decision starts the motion (t0)
//     -> watches the link: each crossing of the target, once seen (perceptual threshold and
//        delay), elicits a P300 (and/or an ErrP, person.crossing_erps) in eeg_synth, with the
//        subject's latency draw and miss probability
//     -> the P300 (ErrP) decoder's detections reach the controller (models/control), whose
//        armature voltage drives the CVODE motor of that joint, coupled to the ODE arm
//   until the controller stops the link; the final error is read settle_hold later, and the
//   person decides on the next link.
//
// The BCI listens to one decoder at a time (selection -> direction -> motion), as the paper's
// sequence of SSVEP, MI and P300 implies; only that decoder is evaluated each hop.
//
// Numerical faults (issue 17) end what they hit and nothing more: a subject whose decoders cannot
// be calibrated (run::CalibrationFailure) runs no trial, and metrics.json says why
// (per_subject[k].calibration_failed, and calibrations_failed counts them; both keys appear only
// when some calibration failed); a trial whose arm or motors fail, or whose decoder meets a
// non-finite EEG window, ends its open movement as "failed: <reason>" (trials.csv's status); the
// run goes on with the next trial and subject either way.
#include <cstdint>
#include <functional>

#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/run/rakshit2020/closed_loop_trial.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

ExperimentOutput run_closed_loop(const scenario::Scenario& scenario, const Progress& progress = {});

// Faults a test injects to show what a numerical fault does to a run (issue 17): a change of a
// subject's calibration recording, and per trial a TrialFaults. No scenario key reaches them.
// Tests that change the calibration recording must run without the calibration cache
// (online.cache: false), which knows nothing of the change.
struct ClosedLoopFaults {
  CalibrationRecordingFault calibration;
  std::function<TrialFaults(std::uint64_t subject, std::uint64_t trial)> trial;
};
ExperimentOutput run_closed_loop(const scenario::Scenario& scenario, const Progress& progress, const ClosedLoopFaults& faults);

}  // namespace bcisim::run
