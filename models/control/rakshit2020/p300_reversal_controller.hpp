#pragma once
// The proposed controller of paper 1 (Rakshit et al. 2020, Section II.C pseudo-code, Section IV.A,
// eq. (11)): MI starts the selected link, every P300 (the person saw the link cross its target)
// reverses it, and the speed decays exponentially until it falls below a threshold.
//
// Default semantics (decay = kContinuous, eq. (11) read literally):
//   motion starts when the MI direction decision arrives, at t0;
//   V(t) = s * v0 * exp(-lambda (t - t0)),  s = +1/-1 the MI direction (rotation.hpp),
//   s flips at every P300 detection ((-1)^i of eq. (11), "reverse ... with the same speed as it
//   had just before zero-crossing", Section IV.A item 2);
//   the link stops for good (V = 0, finished) at the first tick where v0 exp(-lambda (t - t0))
//   < epsilon (Section IV.A item 3), i.e. within one tick after t0 + ln(v0 / epsilon) / lambda.
// The envelope depends on the time since t0 only, so the decay goes on between reversals and
// during a reversal pause.
//
// Option decay = kPerCrossing (a reading of pseudo-code step 5, "omega = omega' x e^{-lambda t}",
// omega' the speed just before the crossing): the speed is constant between reversals and is
// multiplied by exp(-lambda dT) at each reversal, dT the time since the previous reversal (or
// since t0 for the first one), so after a reversal it equals the continuous envelope at that
// reversal. per_crossing_dt_s > 0 fixes dT instead (the derivation of eq. (14)-(17) takes
// T_{i+1} = T_i + dT with dT = 1 s, and the pseudo-code counts t in iterations). The stop test is
// the same (speed < epsilon, checked at the ticks); without further P300s the link keeps its
// speed until max_duration_s.
//
// Option reversal_pause_s > 0 ("stop it temporarily, and reverse", step 5): after each P300 the
// voltage is 0 for that long, then the link moves in the new direction. A P300 during a pause
// flips again and restarts the pause (every P300 flips, whatever the state of the motion).
//
// Safety: max_duration_s after begin_movement() the link stops ("timeout") whatever happened.
// The person performs MI once per link (Section VIII): MI decisions after motion started are
// ignored (logged as "mi_ignored"), and so is a P300 before it ("p300_ignored"). "No MI"
// decisions and ErrP are not used.
//
// The loop is closed through the brain only: the controller has no measure of the error's
// magnitude (Section IV.A), so voltage_v() does not use the measured angle.
//
// Reach: with kContinuous the link travels at most v0/lambda volt-seconds times the link speed per
// volt (about 8 V s with the defaults), so the scenario must make the target reachable.
//
// Events: "begin" {start_angle_rad}; "motion_start" {direction, speed_v}; "reversal" {direction,
// speed_v, index}; "pause" {duration_s}; "stop" {speed_v, reversals}; "timeout" {reversals};
// "mi_ignored" {direction}; "p300_ignored" {}. direction is +1 (clockwise) or -1.
#include <string>

#include "models/control/rakshit2020/link_controller.hpp"

namespace bcisim::control {

enum class DecayMode { kContinuous, kPerCrossing };

struct P300ReversalParams {
  // Start-up armature voltage, V. Below the root-locus margin 0 < K < 4.12 of Section IV
  // (v0 = K, lambda = 0.5); not enforced, so that sweeps can cross it.
  double v0_v = 4.0;
  double lambda_per_s = 0.5;   // decay factor of eq. (11) (Table X: 0.1, 0.5, 1), 1/s, > 0
  // Stop threshold on the voltage magnitude, V (the paper's "user-defined threshold" on speed,
  // estimated per link by experiment; 0.1 V is 2.5 % of v0). With the defaults the motion lasts
  // ln(40)/0.5 = 7.38 s.
  double epsilon_v = 0.1;
  DecayMode decay = DecayMode::kContinuous;
  double per_crossing_dt_s = 0.0;  // kPerCrossing only: 0 = the measured interval, > 0 = fixed dT
  double reversal_pause_s = 0.0;   // V = 0 for this long after each P300, s
  double max_duration_s = 60.0;    // from begin_movement(), s
};

// Empty when valid, otherwise what is wrong, naming the field (for the scenario layer).
std::string validation_error(const P300ReversalParams& params);

class P300ReversalController final : public LinkController {
 public:
  // Throws std::invalid_argument when validation_error(params) is not empty.
  explicit P300ReversalController(const P300ReversalParams& params = {});

  void begin_movement(double t_s, double start_angle_rad) override;
  void on_mi_direction(double t_s, Rotation r) override;
  void on_p300(double t_s) override;
  double voltage_v(double t_s, double measured_angle_rad) override;
  // While moving: eq. (11), s v0 exp(-lambda (t - t0)) (decay: per_crossing, the piece's
  // constant speed); 0 in a pause.
  std::optional<plant::VoltageProfile> continuous_voltage(double t_s) const override;
  bool finished() const override { return phase_ == Phase::kFinished; }

  const P300ReversalParams& params() const { return params_; }
  int reversal_count() const { return reversals_; }

 private:
  enum class Phase { kIdle, kArmed, kMoving, kFinished };

  // Speed magnitude commanded at t (before the epsilon test and the pause), V.
  double speed_v(double t_s) const;
  void finish(double t_s, std::string kind, std::vector<ControlField> fields);

  P300ReversalParams params_;
  Phase phase_ = Phase::kIdle;
  double begin_t_s_ = 0.0;
  double t0_s_ = 0.0;                 // motion start (MI decision), s
  Rotation direction_ = Rotation::kClockwise;
  double segment_speed_v_ = 0.0;      // kPerCrossing: speed held since the last reversal, V
  double last_reversal_t_s_ = 0.0;    // kPerCrossing: time of the last reversal (t0 at first), s
  double pause_until_s_ = 0.0;        // V = 0 before this time, s
  int reversals_ = 0;
};

}  // namespace bcisim::control
