#pragma once
// An armature voltage that is a known function of time over a communication step, handed to the
// integrator as the function it is instead of a sample held over the step (issue 16): eq. (11)'s
// exponential held as a 10 ms staircase is a jump at every control tick, and every jump restarts
// CVODE's BDF history (739 restarts in one movement of paper 1); as a function it is one smooth
// input from the motion start to the first reversal.
//
//   V(t) = amplitude_v * exp(-decay_per_s * (t - t_ref_s))
//
// decay_per_s = 0 is a constant voltage (amplitude_v; t_ref_s is then ignored and should be 0);
// the proposed controller of paper 1 commands eq. (11), s v0 exp(-lambda (t - t0)), as one
// profile per piece of motion (models/control/rakshit2020/p300_reversal_controller.hpp). Two
// successive steps with equal profiles are one smooth input; a different profile is a jump.
#include <cmath>

namespace bcisim::plant {

struct VoltageProfile {
  double amplitude_v = 0.0;
  double decay_per_s = 0.0;   // 1/s, >= 0
  double t_ref_s = 0.0;       // s

  static constexpr VoltageProfile constant(double v) { return VoltageProfile{v, 0.0, 0.0}; }
  bool is_constant() const { return decay_per_s == 0.0; }
  double at(double t_s) const {
    if (decay_per_s == 0.0) return amplitude_v;
    return amplitude_v * std::exp(-decay_per_s * (t_s - t_ref_s));
  }
  bool finite() const { return std::isfinite(amplitude_v) && std::isfinite(decay_per_s) && std::isfinite(t_ref_s); }
  bool operator==(const VoltageProfile&) const = default;
};

}  // namespace bcisim::plant
