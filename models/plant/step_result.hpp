#pragma once
// Outcome of one DcMotor::advance_to() call. Failures are values, never exceptions: the caller
// (the run loop) decides whether to stop the run, and the reason names the CVODE flag and time.
#include <string>
#include <utility>

namespace bcisim::plant {

struct StepResult {
  bool ok = true;
  std::string reason;        // empty when ok; otherwise e.g. "CV_TOO_MUCH_WORK at t = 0.001 s: ..."
  double time_s = 0.0;       // time reached (== requested t_end when ok), s

  explicit operator bool() const { return ok; }
  static StepResult success(double t_s) { return StepResult{true, {}, t_s}; }
  static StepResult failure(std::string why, double t_s) {
    return StepResult{false, std::move(why), t_s};
  }
};

}  // namespace bcisim::plant
