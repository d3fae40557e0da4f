#pragma once
// `bhattacharyya/online` (`bcisim run`): paper 3's online experiment (Section 4.2, Table 3) as a
// closed loop on the event kernel. Per subject the decoder is calibrated on the subject's three
// simulated training sessions (causal filters, as it decodes online), then each run:
//   - a target drawn from online.target_theta / target_phi; the arm at rest at online.start;
//   - the person sees the arm's set-point and the target and imagines one step towards it
//     (models/subject/bhattacharyya/reaching_person.hpp: Table 1's imagery, Fig. 5's order), from
//     online.reaction after each new set-point; eeg_synth turns that into EEG;
//   - every 500 ms (Section 3.2: 125 samples at 250 Hz) the decoder (or its oracle twin) decides
//     on the last window; Table 1 turns the label into a set-point step
//     (models/control/bhattacharyya/motor_imagery_commands.hpp);
//   - the planner (Section 2) plans the segment from the current set-point and velocity to the
//     new set-point with online.optimizer; every decision is a segment (a no-motion command too:
//     the arm must come back to its via-point, velocity being continuous), lasting
//     planner.segment_duration;
//   - the run is a successful hit when both joints are within online.tolerance of the target
//     (at the end of that segment), and stops unsuccessful after online.max_duration.
// Metrics (Table 3): % successful hits; % deviation of the unsuccessful ones = 100 x the joint-
// space distance left / the start's distance to the target (our definition; the paper gives
// none); the time to reach each of the targets (successful runs, from the first decision to the
// end of the last segment); the energy of a run (the sum of its segments' F_K, J s); beside them
// the decoder's online accuracy against the person's intention (pooled over all decisions).
// The arm is the planned trajectory itself (the paper's simulated arm), or with online.ode_arm
// also the ODE arm with its CVODE motors following every planned segment on 1 ms physics events
// (the plans keep planner.limits, so the motors can follow them); a failed arm ends the run as
// failed with its reason, counted as no hit and left out of the deviation. So does a decoder
// window that holds a NaN or an infinity (issue 17's numerical faults; never in a sound run): the
// decoder refuses it, and the run fails with "non-finite EEG reached the MI decoder". Only when a
// run failed, metrics.json has "failed_runs" and "run_failures" ({subject, run, reason}).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "engine/kernel/event_log.hpp"
#include "engine/run/bhattacharyya/training_features.hpp"
#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/scenario/scenario_config.hpp"
#include "models/control/bhattacharyya/motor_imagery_commands.hpp"
#include "models/decoders/bhattacharyya/mi_tree_decoder.hpp"

namespace bcisim::run::bhattacharyya {

// Faults a test injects into a run (no scenario key reaches them).
struct OnlineRunFaults {
  // Sees every block of recorded EEG (recorded channels x samples, uV) before the decoder's
  // filters do; `first_sample` is the block's first sample in the run (e.g. writes a NaN into it).
  std::function<void(Eigen::MatrixXd& block, std::int64_t first_sample)> eeg;
  // run_online: changes the subject's training features before its decoder is fitted (the
  // faults of run 0 are asked for it), e.g. a NaN, so that the calibration fails.
  std::function<void(TrainingFeatures& features)> calibration;
};

ExperimentOutput run_online(const scenario::Scenario& scenario, const Progress& progress = {});
// The same with `faults(subject, run)` injected into each run.
ExperimentOutput run_online(const scenario::Scenario& scenario, const Progress& progress,
                            const std::function<OnlineRunFaults(std::uint64_t subject, int run)>& faults);

// The pieces of run_online, for benchmarks and tests.
// The subject's decoder calibrated on its simulated training sessions (causal filters); empty
// when online.decoder is the oracle twin. *windows (if set) receives the calibration windows.
// Throws when the decoder cannot be calibrated (features with a NaN, a classifier that refuses
// them); run_online then fails the subject's calibration and runs none of its runs. `fault`
// (tests) changes the features before the decoder is fitted.
std::optional<decoders::bhattacharyya::MiTreeDecoder> calibrate_online_decoder(const scenario::Scenario& scenario, std::uint64_t subject,
                                                                               double* windows = nullptr,
                                                                               const std::function<void(TrainingFeatures&)>& fault = {});
struct OnlineRunResult {
  int target = 0;  // index into online.target_theta / target_phi
  bool success = false;
  double time_s = 0.0;
  double deviation_pct = 0.0;
  int decisions = 0;
  int intended_correct = 0;
  double energy_j_s = 0.0;
  double simulated_s = 0.0;  // the kernel's clock at the end of the run
  control::bhattacharyya::SetPoint final_setpoint;
  // With online.ode_arm: the ODE arm along the planned segments.
  bool arm_driven = false;
  std::string arm_failure;          // empty unless the arm or its controller failed (the run fails)
  std::string decoder_failure;      // empty unless the decoder refused a window (the run fails)
  double arm_electrical_j = 0.0;    // drawn by both motors over the run
  double arm_max_error_deg = 0.0;   // largest |q - q_ref| of either joint
  std::int64_t arm_saturated_ticks = 0;
};
// One run of `subject` on the event kernel; `decoder` null = the oracle twin. Appends to `log`.
OnlineRunResult simulate_online_run(const scenario::Scenario& scenario, std::uint64_t subject, int run,
                                    const decoders::bhattacharyya::MiTreeDecoder* decoder, kernel::EventLog& log, const OnlineRunFaults& faults = {});

}  // namespace bcisim::run::bhattacharyya
