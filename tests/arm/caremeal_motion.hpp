#pragma once
// Test and benchmark support: the Caremeal-like robot (models/arm/caremeal.hpp) on the ODE arm
// with its seven CVODE motors, driven joint by joint from minimum-jerk references
// (models/control/min_jerk_trajectory.hpp) by the tracking controller
// (models/control/joint_tracking_controller.hpp), one 1 ms control tick at a time. Time is the
// integer tick count; seconds are computed from it (DESIGN.md, "Time").
//
// A move runs from the previous move's goal (the reference, not the measured angles, so the
// reference never jumps) to a new goal over the min-jerk duration set by the joints' planning
// speeds (a fraction of the URDF speed limits), then holds the goal for a settling time.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "models/arm/arm_factory.hpp"
#include "models/arm/caremeal.hpp"
#include "models/control/joint_tracking_controller.hpp"

namespace bcisim::arm::test_support {

using Pose = std::array<double, caremeal::kJointCount>;   // rad, caremeal::kJointNames order

struct MotionOptions {
  double speed_fraction = 0.5;    // planning speed = this fraction of each URDF speed limit
  double settle_s = 0.5;          // the goal is held this long after the move's end
  double reach_tolerance_rad = 0.1 * kernel::kDegToRad;   // "reached": every joint within it
  control::ServoDesign servo{15.0, 1.0, caremeal::kRatedVoltageV};
  bool record_angles = false;     // keep every tick's link angles (determinism tests)
  VoltageHold hold = VoltageHold::kZeroOrder;   // how each tick's voltages reach the motors
};

struct MoveReport {
  std::string name;
  std::string failure;                    // empty unless the arm or the controller failed
  double start_s = 0.0;
  double duration_s = 0.0;                // T of the min-jerk move
  double max_error_at_end_rad = 0.0;      // max over joints of |q - goal| at t0 + T
  double max_error_after_settle_rad = 0.0;   // the same settle_s later
  double max_tracking_error_rad = 0.0;    // max over the move and joints of |q - q_ref|
  // From t0: the time after which every joint stays within reach_tolerance_rad of the goal up
  // to the end of the settling window (duration + settle_s if it never settles).
  double reach_time_s = 0.0;
  std::int64_t saturated_ticks = 0;       // ticks with at least one joint at ±V_max
  bool ok() const { return failure.empty(); }
};

class CaremealMotion {
 public:
  // The arm from `arm_options` (caremeal::arm_options() or a variant); the controller's gains
  // from each joint's motor and gear. Empty with the reason in *error when something is refused.
  static std::unique_ptr<CaremealMotion> create(const ArmOptions& arm_options,
                                                const MotionOptions& options, std::string* error);

  MoveReport move_to(const std::string& name, const Pose& goal);

  ArmPlant& arm() { return *arm_; }
  double time_s() const;
  const std::vector<Pose>& recorded_angles() const { return recorded_angles_; }
  const MotionOptions& options() const { return options_; }

 private:
  CaremealMotion(std::unique_ptr<ArmPlant> arm, control::JointTrackingController controller,
                 std::vector<double> planning_speed_rad_s, const MotionOptions& options);
  // One control tick: the voltages for the reference at tick_, then the arm over one step.
  struct TickOutcome {
    std::string failure;      // empty unless the controller or the arm failed
    bool saturated = false;   // a joint's command was clipped at ±V_max
  };
  TickOutcome tick(const control::JointReference& reference);
  Pose measured_angles() const;

  std::unique_ptr<ArmPlant> arm_;
  control::JointTrackingController controller_;
  std::vector<double> planning_speed_rad_s_;
  MotionOptions options_;
  Pose goal_{};
  std::int64_t tick_ = 0;
  std::vector<Pose> recorded_angles_;
};

// The feeding movement of Section 3.2 for food container `food`: the grab arm home -> food ->
// hand-over -> home, then the spoon arm home -> mouth -> home. Each entry is (name, goal pose).
std::vector<std::pair<std::string, Pose>> feeding_cycle(std::size_t food);

}  // namespace bcisim::arm::test_support
