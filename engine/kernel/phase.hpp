#pragma once
// The phase fixes the order of events scheduled for the same instant (DESIGN.md, "The kernel"):
// physics -> perception -> eeg -> decode -> control -> record. The continuous models advance
// first, the simulated person then perceives the new state, its brain produces EEG, decoders
// read the EEG, controllers act on decisions, and recorders see the final state of the instant.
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
