#include "tests/arm/caremeal_motion.hpp"

#include <algorithm>
#include <cmath>

#include "models/control/ha2021/meal_cycle_controller.hpp"
#include "models/control/min_jerk_trajectory.hpp"

namespace bcisim::arm::test_support {

namespace {

constexpr std::int64_t kTickNs = 1'000'000;   // 1 ms control tick = the arm's step h
double seconds_at(std::int64_t tick) { return static_cast<double>(tick * kTickNs) * 1e-9; }
std::int64_t ticks_in(double seconds) { return static_cast<std::int64_t>(std::ceil(seconds * 1e3 - 1e-9)); }

}  // namespace

std::unique_ptr<CaremealMotion> CaremealMotion::create(const ArmOptions& arm_options,
                                                       const MotionOptions& options,
                                                       std::string* error) {
  auto made = make_arm_plant(arm_options);
  if (!made) {
    *error = made.error;
    return nullptr;
  }
  std::unique_ptr<ArmPlant> arm = std::move(*made.value);
  // The servos and planning speeds the meal cycle uses (models/control/ha2021).
  auto params = control::ha2021::caremeal_cycle_params(arm_options, options.speed_fraction, options.servo, error);
  if (!params) return nullptr;
  std::vector<control::JointServoParams> servos = params->servos;
  std::vector<double> speeds = params->planning_speed_rad_s;
  auto controller = control::JointTrackingController::create(std::move(servos));
  if (!controller) {
    *error = controller.error;
    return nullptr;
  }
  std::unique_ptr<CaremealMotion> motion(
      new CaremealMotion(std::move(arm), std::move(*controller.value), std::move(speeds), options));
  motion->goal_ = motion->measured_angles();
  if (options.record_angles) motion->recorded_angles_.push_back(motion->goal_);
  return motion;
}

CaremealMotion::CaremealMotion(std::unique_ptr<ArmPlant> arm,
                               control::JointTrackingController controller,
                               std::vector<double> planning_speed_rad_s,
                               const MotionOptions& options)
    : arm_(std::move(arm)),
      controller_(std::move(controller)),
      planning_speed_rad_s_(std::move(planning_speed_rad_s)),
      options_(options) {}

double CaremealMotion::time_s() const { return seconds_at(tick_); }

Pose CaremealMotion::measured_angles() const {
  Pose q{};
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = arm_->link_angle_rad(i);
  return q;
}

CaremealMotion::TickOutcome CaremealMotion::tick(const control::JointReference& reference) {
  std::array<double, caremeal::kJointCount> angles{};
  std::array<double, caremeal::kJointCount> speeds{};
  std::array<double, caremeal::kJointCount> volts{};
  for (std::size_t i = 0; i < angles.size(); ++i) {
    angles[i] = arm_->link_angle_rad(i);
    speeds[i] = arm_->link_speed_rad_s(i);
  }
  control::TrackingTick info;
  if (auto why = controller_.voltages(reference, angles, speeds, volts, &info)) return {*why};
  const StepResult r = arm_->advance_to(seconds_at(tick_ + 1), volts, options_.hold);
  if (!r) return {r.reason};
  ++tick_;
  if (options_.record_angles) recorded_angles_.push_back(measured_angles());
  return {std::string(), info.saturated_joints > 0};
}

MoveReport CaremealMotion::move_to(const std::string& name, const Pose& goal) {
  MoveReport report;
  report.name = name;
  report.start_s = time_s();
  auto trajectory = control::MinJerkTrajectory::with_max_speeds(goal_, goal, report.start_s,
                                                                planning_speed_rad_s_);
  if (!trajectory) {
    report.failure = trajectory.error;
    return report;
  }
  report.duration_s = trajectory.value->duration_s();
  const std::int64_t move_ticks = ticks_in(report.duration_s);
  const std::int64_t total_ticks = move_ticks + ticks_in(options_.settle_s);
  const std::int64_t first = tick_;
  std::int64_t last_outside = 0;   // ticks after `first` of the last sample outside tolerance
  control::JointReference reference;
  auto worst_error = [&](const Pose& target) {
    double worst = 0.0;
    for (std::size_t i = 0; i < target.size(); ++i)
      worst = std::max(worst, std::abs(arm_->link_angle_rad(i) - target[i]));
    return worst;
  };
  for (std::int64_t k = 0; k < total_ticks; ++k) {
    trajectory.value->sample(time_s(), reference);
    Pose ref_position{};
    std::copy(reference.position_rad.begin(), reference.position_rad.end(), ref_position.begin());
    report.max_tracking_error_rad = std::max(report.max_tracking_error_rad, worst_error(ref_position));
    const TickOutcome outcome = tick(reference);
    if (!outcome.failure.empty()) {
      report.failure = outcome.failure;
      return report;
    }
    if (outcome.saturated) ++report.saturated_ticks;
    const std::int64_t done = tick_ - first;
    const double error = worst_error(goal);
    if (error > options_.reach_tolerance_rad) last_outside = done;
    if (done == move_ticks) report.max_error_at_end_rad = error;
  }
  report.max_error_after_settle_rad = worst_error(goal);
  report.reach_time_s = seconds_at(last_outside);
  goal_ = goal;
  return report;
}

std::vector<std::pair<std::string, Pose>> feeding_cycle(std::size_t food) {
  using namespace caremeal;
  const std::string what = kFoodNames[food];
  return {{"grab home -> " + what, joint_angles(kGrabFood[food], kSpoonHome)},
          {what + " -> hand-over", joint_angles(kGrabHandOver, kSpoonHome)},
          {"hand-over -> grab home", joint_angles(kGrabHome, kSpoonHome)},
          {"spoon home -> mouth", joint_angles(kGrabHome, kSpoonMouth)},
          {"mouth -> spoon home", joint_angles(kGrabHome, kSpoonHome)}};
}

}  // namespace bcisim::arm::test_support
