// The Caremeal-like robot moving (tests/arm/caremeal_motion.hpp): minimum-jerk references
// tracked by the joint controller on the ODE arm with its seven CVODE motors. For every food
// container, the feeding movement of Section 3.2 (grab home -> food -> hand-over -> home; spoon
// home -> mouth -> home) reaches each goal; the energy books close as paper 1's arm does
// (DESIGN.md: within 1 %); the same run twice is bit-identical.
//
// Tolerances (stated here, measured values printed by the tests and quoted in models/arm/README):
//   at the end of each min-jerk move (t0 + T): every joint within 0.1 deg of its goal;
//   after 0.3 s of settling at the goal: within 0.05 deg; "reached" (within 0.1 deg for good)
//   no later than the move's end T.
// What is left after settling (about a hundredth of a degree) is the gear's loss: it passes η of
// the power when it drives and asks 1/η when back-driven (gear_coupling.hpp), a resistance like
// dry friction of up to τ_g (1/η - 1) / N at the motor, regularised within 1e-3 rad/s of
// standstill into a steep damper. The PD's small restoring voltage near the goal pulls the joint
// in against it only slowly (it creeps), so 0.3 s after the move 0.01 deg remain for the
// shoulder; with lossless gears the same move settles some fifty times closer. The controller
// has no integral action (none is needed at this size).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "models/arm/caremeal.hpp"
#include "tests/arm/caremeal_motion.hpp"

namespace bcisim::arm {
namespace {

using kernel::kRadToDeg;
using test_support::CaremealMotion;
using test_support::MotionOptions;
using test_support::MoveReport;

constexpr double kEndToleranceDeg = 0.1;
constexpr double kSettledToleranceDeg = 0.05;
constexpr double kSettleS = 0.3;

std::unique_ptr<CaremealMotion> make_motion(const MotionOptions& options = {},
                                            const ArmOptions& arm = caremeal::arm_options()) {
  std::string error;
  auto motion = CaremealMotion::create(arm, options, &error);
  EXPECT_TRUE(motion) << error;
  return motion;
}

MotionOptions settling(double settle_s = kSettleS) {
  MotionOptions o;
  o.settle_s = settle_s;
  return o;
}

void print(const MoveReport& r) {
  std::printf("%-28s T %.3f s  end %.4f deg  settled %.2e deg  tracking %.4f deg  reached %.3f s"
              "  saturated %lld ticks\n",
              r.name.c_str(), r.duration_s, r.max_error_at_end_rad * kRadToDeg,
              r.max_error_after_settle_rad * kRadToDeg, r.max_tracking_error_rad * kRadToDeg,
              r.reach_time_s, static_cast<long long>(r.saturated_ticks));
}

void expect_reached(const MoveReport& r) {
  ASSERT_TRUE(r.ok()) << r.name << ": " << r.failure;
  EXPECT_LT(r.max_error_at_end_rad * kRadToDeg, kEndToleranceDeg) << r.name;
  EXPECT_LT(r.max_error_after_settle_rad * kRadToDeg, kSettledToleranceDeg) << r.name;
  EXPECT_LE(r.reach_time_s, r.duration_s + 1e-9) << r.name;
  EXPECT_EQ(r.saturated_ticks, 0) << r.name;   // the feed-forward leaves the PD its headroom
}

void expect_books_close(const ArmEnergyAccount& e, const char* what) {
  const double residual = e.residual_j();
  std::printf(
      "energy, %s: in %.4f J = motor stored %.4f + copper %.4f + motor friction %.4f + gear %.4f"
      " + arm mechanical %.4f (kinetic %.2e) + held %.4f + residual %.3g (%.3g %%)\n",
      what, e.electrical_input_j, e.motor_stored_change_j, e.motor_resistive_loss_j,
      e.motor_viscous_loss_j, e.gear_loss_j, e.arm_mechanical_change_j(), e.arm_kinetic_j,
      -e.hold_work_on_links_j, residual, 100.0 * residual / e.electrical_input_j);
  EXPECT_LT(std::abs(residual), 0.01 * e.electrical_input_j) << what;
  EXPECT_GT(e.gear_loss_j, 0.0) << what;
  EXPECT_GT(e.motor_resistive_loss_j, 0.0) << what;
}

// Every food container: the whole feeding movement, each goal reached within the tolerances.
TEST(CaremealArm, FeedingMovementReachesEveryGoalForEveryFood) {
  for (std::size_t food = 0; food < caremeal::kFoodContainerCount; ++food) {
    auto motion = make_motion(settling());
    ASSERT_TRUE(motion);
    for (const auto& [name, goal] : test_support::feeding_cycle(food)) {
      const MoveReport r = motion->move_to(name, goal);
      print(r);
      expect_reached(r);
    }
    for (std::size_t i = 0; i < caremeal::kJointCount; ++i) {
      const JointLimitReport limits = motion->arm().limit_report(i);
      EXPECT_FALSE(limits.speed_limit_exceeded()) << caremeal::kJointNames[i];
      EXPECT_FALSE(limits.effort_limit_exceeded()) << caremeal::kJointNames[i];
    }
  }
}

// The residual error after settling is the gear's loss (the header's explanation): with lossless
// gears (η = 1) the same move settles over twenty times closer (measured: 45 times).
TEST(CaremealArm, ResidualErrorComesFromTheGearsBackDrivingLoss) {
  const auto rice = caremeal::joint_angles(caremeal::kGrabFood[0], caremeal::kSpoonHome);
  auto lossy = make_motion(settling());
  ArmOptions lossless_options = caremeal::arm_options();
  for (auto& [name, drive] : lossless_options.joint_drives) drive.gear_efficiency = 1.0;
  auto lossless = make_motion(settling(), lossless_options);
  ASSERT_TRUE(lossy && lossless);
  const MoveReport with_loss = lossy->move_to("grab home -> rice, eta 0.8", rice);
  const MoveReport without = lossless->move_to("grab home -> rice, eta 1", rice);
  print(with_loss);
  print(without);
  ASSERT_TRUE(with_loss.ok() && without.ok());
  EXPECT_LT(without.max_error_after_settle_rad, 0.05 * with_loss.max_error_after_settle_rad);
}

// VoltageHold::kRamp (the meal loop's meal.voltage_hold: ramp): the servo's voltages, new at every
// 1 ms tick, ramped from the previous tick's instead of held. The moves are the same to a few
// thousandths of a degree (the command arrives half a tick later on average in a 2.4 Hz loop) and
// the motors' CVODE, no longer restarted at every tick, takes far fewer steps.
TEST(CaremealArm, RampedServoVoltagesKeepTheMovesAtFewerSolverSteps) {
  const auto rice = caremeal::joint_angles(caremeal::kGrabFood[0], caremeal::kSpoonHome);
  MotionOptions ramped_options = settling();
  ramped_options.hold = VoltageHold::kRamp;
  auto held = make_motion(settling());
  auto ramped = make_motion(ramped_options);
  ASSERT_TRUE(held && ramped);
  const MoveReport a = held->move_to("grab home -> rice, held", rice);
  const MoveReport b = ramped->move_to("grab home -> rice, ramped", rice);
  print(a);
  print(b);
  ASSERT_TRUE(a.ok() && b.ok());
  long steps_held = 0, steps_ramped = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < caremeal::kJointCount; ++i) {
    steps_held += held->arm().motor_solver_stats(i).steps;
    steps_ramped += ramped->arm().motor_solver_stats(i).steps;
    worst = std::max(worst, std::abs(held->arm().link_angle_rad(i) - ramped->arm().link_angle_rad(i)));
  }
  std::printf("CVODE steps, seven motors: held %ld, ramped %ld; largest final angle difference %.3g deg\n", steps_held, steps_ramped,
              worst * kRadToDeg);
  EXPECT_LT(worst * kRadToDeg, 0.005);
  EXPECT_LT(std::abs(b.max_tracking_error_rad - a.max_tracking_error_rad) * kRadToDeg, 0.005);
  EXPECT_LT(steps_ramped, steps_held / 2);
}

// The energy account over one feeding movement closes as the Jaco's does: electrical input =
// motor stored change + copper (R_a i²) + motor friction (B_m ω²) + gear losses + change of the
// arms' mechanical energy + what held joints absorb (none here), within 1 % of the input.
TEST(CaremealArm, EnergyBooksCloseOverAFeedingMovement) {
  auto motion = make_motion(settling());
  ASSERT_TRUE(motion);
  for (const auto& [name, goal] : test_support::feeding_cycle(0)) {
    const MoveReport r = motion->move_to(name, goal);
    ASSERT_TRUE(r.ok()) << r.failure;
  }
  const ArmEnergyAccount e = motion->arm().energy();
  expect_books_close(e, "feeding movement (rice)");
  // Back at home: the arms' mechanical energy is where it started, to the settling error.
  EXPECT_LT(std::abs(e.arm_mechanical_change_j()), 1e-3);
  EXPECT_EQ(e.hold_work_on_links_j, 0.0);   // every joint is driven

  // One move alone, where the mechanical term is large: the spoon lifted to the mouth.
  auto lift = make_motion(settling());
  ASSERT_TRUE(lift);
  const auto mouth = caremeal::joint_angles(caremeal::kGrabHome, caremeal::kSpoonMouth);
  ASSERT_TRUE(lift->move_to("spoon home -> mouth", mouth).ok());
  const ArmEnergyAccount up = lift->arm().energy();
  EXPECT_GT(up.arm_mechanical_change_j(), 0.1);   // 0.2 kg raised ~0.2 m: about 0.3 J
  expect_books_close(up, "spoon home -> mouth");
}

TEST(CaremealArm, TwoIdenticalRunsAreBitIdentical) {
  MotionOptions o = settling(0.1);
  o.record_angles = true;
  auto a = make_motion(o);
  auto b = make_motion(o);
  ASSERT_TRUE(a && b);
  for (const auto& [name, goal] : test_support::feeding_cycle(3)) {
    ASSERT_TRUE(a->move_to(name, goal).ok());
    ASSERT_TRUE(b->move_to(name, goal).ok());
  }
  ASSERT_EQ(a->recorded_angles().size(), b->recorded_angles().size());
  EXPECT_GT(a->recorded_angles().size(), 5000u);
  for (std::size_t k = 0; k < a->recorded_angles().size(); ++k)
    for (std::size_t i = 0; i < caremeal::kJointCount; ++i)
      ASSERT_EQ(a->recorded_angles()[k][i], b->recorded_angles()[k][i]) << "tick " << k << " joint " << i;
  EXPECT_EQ(a->arm().energy().residual_j(), b->arm().energy().residual_j());
}

// A diverging plant is a reported failure, not a crash or NaN: the spoon commanded beyond its
// upper limit (60 deg) stops the run with the limit's reason and finite angles.
TEST(CaremealArm, AGoalBeyondALimitFailsWithTheReason) {
  auto motion = make_motion(settling(0.1));
  ASSERT_TRUE(motion);
  auto beyond = caremeal::joint_angles(caremeal::kGrabHome, caremeal::kSpoonHome);
  beyond[caremeal::kFirstSpoonJoint + 1] = 70.0 * kernel::kDegToRad;
  const MoveReport r = motion->move_to("spoon past its limit", beyond);
  ASSERT_FALSE(r.ok());
  std::printf("limit failure: %s\n", r.failure.c_str());
  EXPECT_NE(r.failure.find("caremeal_spoon_joint_2 reached its upper limit"), std::string::npos)
      << r.failure;
  EXPECT_TRUE(motion->arm().failed());
  for (std::size_t i = 0; i < caremeal::kJointCount; ++i)
    EXPECT_TRUE(std::isfinite(motion->arm().link_angle_rad(i)));
}

}  // namespace
}  // namespace bcisim::arm
