#pragma once
// Vocabulary of the simulated person's brain events: motor-imagery kinds, ERP kinds and the
// records the generator hands back so that the caller can log what happened.
#include <optional>
#include <string_view>

#include "engine/kernel/time.hpp"

namespace bcisim::eeg {

// Paper 1: left/right hand (LHMI/RHMI). Paper 3: finger, elbow, shoulder of either side, distinct
// foci along the motor strip (homunculus: fingers lateral, shoulder medial).
enum class MotorImagery {
  kLeftHand, kRightHand, kLeftFinger, kRightFinger, kLeftElbow, kRightElbow, kLeftShoulder, kRightShoulder
};
enum class ErpKind { kP300, kErrP };

// "left_hand", "right_finger", ... (the scenario spelling).
std::string_view to_string(MotorImagery kind);
std::optional<MotorImagery> motor_imagery_from_string(std::string_view name);
// "p300", "errp".
std::string_view to_string(ErpKind kind);
std::optional<ErpKind> erp_kind_from_string(std::string_view name);

// What emit_erp drew for one event: whether the event elicited an ERP, its single-event latency
// (from the stimulus to the peak of the P300, or of the ErrP negativity) and peak amplitude
// (uV at the source's strongest electrode; negative for the ErrP negativity). For an event that
// elicited nothing, latency_s and amplitude_uv are 0 and peak equals stimulus.
struct ErpDraw {
  ErpKind kind = ErpKind::kP300;
  kernel::Time stimulus;  // the time passed to emit_erp
  bool elicited = false;
  double latency_s = 0.0;
  double amplitude_uv = 0.0;
  kernel::Time peak;      // stimulus + latency (rounded to the ns)
};

// A blink that the generator placed on its own (spontaneous, Poisson) - for the event log.
struct BlinkRecord {
  kernel::Time at;        // onset of the lid movement (sample time)
  double amplitude_uv = 0.0;
  double duration_s = 0.0;
};

}  // namespace bcisim::eeg
