#pragma once
// One trial of the closed loop (closed_loop_experiment.hpp describes the loop): a subject moves
// the arm's links to targets drawn from the trial's random stream, the whole loop on one
// kernel::Simulator. The parts with their own state are the person
// (models/subject/rakshit2020/link_task_person.hpp), the BCI's stage machine (bci_sequencer.hpp), the
// controller (models/control) and the movement record (movement_record.hpp); the trial wires
// them to the EEG generator, the decoders and the arm, schedules their events and logs them.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "eeg_synth/subject_profile.hpp"
#include "engine/kernel/event_log.hpp"
#include "engine/run/decoding/online_decoding.hpp"
#include "engine/run/rakshit2020/movement_record.hpp"
#include "engine/scenario/scenario_config.hpp"
#include "models/arm/arm_options.hpp"
#include "models/plant/voltage_profile.hpp"

namespace bcisim::run {

// The decoders each strategy listens to (Table IX: "Only MI", "MI+ErrP", "Proposed scheme").
std::vector<scenario::rakshit2020::DecoderFamily> families_of(scenario::rakshit2020::ControlStrategy strategy);

// Faults a test injects into one trial, to show what a numerical fault does to it (issue 17):
// no scenario key reaches them, and an empty TrialFaults leaves the trial as it is.
struct TrialFaults {
  // Changes the options the trial's arm is built with (e.g. a motor solver allowed one internal
  // step). Options the arm library refuses throw, as make_closed_loop_arm does.
  std::function<void(arm::ArmOptions&)> arm;
  // Changes the armature voltages of every physics step (one per driven joint) before the arm
  // sees them; `t_s` is the step's end (e.g. an absurd voltage that makes the arm explode, a NaN).
  std::function<void(std::vector<plant::VoltageProfile>& voltages, double t_s)> voltages;
  // Sees every block of recorded EEG (recorded channels x samples, uV) before the decoders do;
  // `first_sample` is the block's first sample in the trial (e.g. writes a NaN into it).
  std::function<void(Eigen::MatrixXd& block, std::int64_t first_sample)> eeg;
};

// Runs one trial. `real`: the subject's calibrated decoders (those whose source is not the
// oracle); `trace`: trace.csv's text to append to, or nullptr; `movement_base`: the run's number
// of the trial's first movement. Records go to `log`, in one segment. A fault the trial cannot go
// on from (its arm or motors failed, a decoder met a non-finite EEG window) ends the open
// movement as "failed: <reason>" and the trial with it; it never throws for one.
std::vector<MovementRow> run_closed_loop_trial(const scenario::Scenario& scenario, std::uint64_t subject, std::uint64_t trial,
                                               const eeg::SubjectProfile& profile, const CalibratedDecoders* real,
                                               kernel::EventLog& log, std::string* trace, std::int64_t movement_base,
                                               const TrialFaults& faults = {});

}  // namespace bcisim::run
