#include "models/control/rakshit2020/p300_reversal_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace bcisim::control {

std::string validation_error(const P300ReversalParams& p) {
  // Written as !(x > 0) so that NaN is rejected too.
  if (!(p.v0_v > 0.0) || !std::isfinite(p.v0_v)) return "v0_v must be a positive number of volts";
  if (!(p.lambda_per_s > 0.0) || !std::isfinite(p.lambda_per_s))
    return "lambda_per_s must be > 0 (Section II.C: lambda > 0)";
  if (!(p.epsilon_v > 0.0) || !(p.epsilon_v < p.v0_v)) return "epsilon_v must be in (0, v0_v)";
  if (!(p.per_crossing_dt_s >= 0.0) || !std::isfinite(p.per_crossing_dt_s))
    return "per_crossing_dt_s must be >= 0 (0: measured interval)";
  if (!(p.reversal_pause_s >= 0.0) || !std::isfinite(p.reversal_pause_s))
    return "reversal_pause_s must be >= 0";
  if (!(p.max_duration_s > 0.0)) return "max_duration_s must be > 0";
  return {};
}

P300ReversalController::P300ReversalController(const P300ReversalParams& params) : params_(params) {
  if (const std::string why = validation_error(params_); !why.empty())
    throw std::invalid_argument("P300ReversalController: " + why);
}

void P300ReversalController::begin_movement(double t_s, double start_angle_rad) {
  phase_ = Phase::kArmed;
  begin_t_s_ = t_s;
  t0_s_ = t_s;
  direction_ = Rotation::kClockwise;
  segment_speed_v_ = 0.0;
  last_reversal_t_s_ = t_s;
  pause_until_s_ = t_s;
  reversals_ = 0;
  emit(t_s, "begin", {{"start_angle_rad", start_angle_rad}});
}

void P300ReversalController::on_mi_direction(double t_s, Rotation r) {
  if (phase_ != Phase::kArmed) {  // MI once per link (Section VIII); later decisions are noise
    emit(t_s, "mi_ignored", {{"direction", sign(r)}});
    return;
  }
  phase_ = Phase::kMoving;
  t0_s_ = t_s;
  direction_ = r;
  segment_speed_v_ = params_.v0_v;
  last_reversal_t_s_ = t_s;
  pause_until_s_ = t_s;
  emit(t_s, "motion_start", {{"direction", sign(r)}, {"speed_v", params_.v0_v}});
}

void P300ReversalController::on_p300(double t_s) {
  if (phase_ != Phase::kMoving || t_s < t0_s_) {
    emit(t_s, "p300_ignored");
    return;
  }
  direction_ = opposite(direction_);  // the (-1)^i of eq. (11)
  ++reversals_;
  if (params_.decay == DecayMode::kPerCrossing) {
    const double dt_s =
        params_.per_crossing_dt_s > 0.0 ? params_.per_crossing_dt_s : t_s - last_reversal_t_s_;
    segment_speed_v_ *= std::exp(-params_.lambda_per_s * dt_s);
    last_reversal_t_s_ = t_s;
  }
  emit(t_s, "reversal",
       {{"direction", sign(direction_)}, {"speed_v", speed_v(t_s)}, {"index", double(reversals_)}});
  if (params_.reversal_pause_s > 0.0) {
    pause_until_s_ = t_s + params_.reversal_pause_s;
    emit(t_s, "pause", {{"duration_s", params_.reversal_pause_s}});
  }
}

double P300ReversalController::speed_v(double t_s) const {
  if (params_.decay == DecayMode::kContinuous)
    return params_.v0_v * std::exp(-params_.lambda_per_s * (t_s - t0_s_));  // eq. (11)
  return segment_speed_v_;
}

void P300ReversalController::finish(double t_s, std::string kind, std::vector<ControlField> fields) {
  phase_ = Phase::kFinished;
  emit(t_s, std::move(kind), std::move(fields));
}

double P300ReversalController::voltage_v(double t_s, double /*measured_angle_rad*/) {
  if (phase_ == Phase::kIdle || phase_ == Phase::kFinished) return 0.0;
  if (t_s - begin_t_s_ >= params_.max_duration_s) {
    finish(t_s, "timeout", {{"reversals", double(reversals_)}});
    return 0.0;
  }
  if (phase_ == Phase::kArmed || t_s < t0_s_) return 0.0;
  const double speed = speed_v(t_s);
  if (speed < params_.epsilon_v) {  // Section IV.A item 3: below the threshold, stop
    finish(t_s, "stop", {{"speed_v", speed}, {"reversals", double(reversals_)}});
    return 0.0;
  }
  if (t_s < pause_until_s_) return 0.0;  // "stop it temporarily" (step 5)
  return sign(direction_) * speed;
}

std::optional<plant::VoltageProfile> P300ReversalController::continuous_voltage(double t_s) const {
  if (phase_ != Phase::kMoving || t_s < t0_s_) return std::nullopt;
  if (t_s < pause_until_s_) return plant::VoltageProfile::constant(0.0);
  const double s = sign(direction_);
  if (params_.decay == DecayMode::kContinuous) return plant::VoltageProfile{s * params_.v0_v, params_.lambda_per_s, t0_s_};  // eq. (11)
  return plant::VoltageProfile::constant(s * segment_speed_v_);
}

}  // namespace bcisim::control
