#pragma once
// The phase fixes the order of events scheduled for the same instant (DESIGN.md, "The kernel"):
// physics -> perception -> eeg -> decode -> control -> record. The continuous models advance
// first, the simulated person then perceives the new state, its brain produces EEG, decoders
// read the EEG, controllers act on decisions, and recorders see the final state of the instant.
//
// The step contract of the continuous models (DESIGN.md, "The kernel"), written here once:
//   the physics event at t integrates the interval [t - h, t] with the input that the control
//   phase set at t - h held over it (a zero-order hold, or a known function of time such as the
//   geared arm's first-order hold of its coupling inputs, models/arm/geared_ode_arm.hpp);
//   every later phase at t (perception, eeg, decode, control, record) therefore sees the state
//   at t, and an input the control phase sets at t is held over the next interval [t, t + h].
// A crossing inside an interval (a link passing its target) is located by interpolation and
// stamped with its own time, not the step's.
#include <cstdint>
#include <string_view>

namespace bcisim::kernel {

enum class Phase : std::uint8_t { physics = 0, perception = 1, eeg = 2, decode = 3, control = 4, record = 5 };

constexpr std::string_view to_string(Phase p) {
  switch (p) {
    case Phase::physics: return "physics";
    case Phase::perception: return "perception";
    case Phase::eeg: return "eeg";
    case Phase::decode: return "decode";
    case Phase::control: return "control";
    case Phase::record: return "record";
  }
  return "?";
}

}  // namespace bcisim::kernel
