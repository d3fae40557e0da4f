// `arm: jaco_ode` (models/arm/geared_ode_arm.hpp): three CVODE motors coupled through 160:1
// gears to the ODE Jaco j2n6s300. DESIGN.md's tests of the coupling: halving h changes link
// trajectories by < 0.1 % of the move; energy in = stored + dissipated within 1 %.
#include <gtest/gtest.h>
#include <ode/odemath.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/arm/arm_factory.hpp"
#include "models/arm/geared_ode_arm.hpp"
#include "models/arm/jaco_j2n6s300.hpp"
#include "models/arm/ode_articulated_arm.hpp"
#include "models/arm/robot_description.hpp"
#include "models/arm/ode_library.hpp"

namespace bcisim::arm {
namespace {

using Volts = std::array<double, 3>;
double seconds_at(std::int64_t k) { return static_cast<double>(k * 1'000'000) * 1e-9; }

std::unique_ptr<GearedOdeArm> make(const ArmOptions& o = {}) {
  auto arm = GearedOdeArm::create(o);
  EXPECT_TRUE(arm) << arm.error;
  return arm ? std::move(*arm.value) : nullptr;
}

struct Trace {
  std::vector<std::array<double, 3>> angles_rad;   // one row per 1 ms
  StepResult last;
};

// Runs `steps` 1 ms communication steps; `at_step` may brake or release before step k.
Trace run(GearedOdeArm& arm, std::int64_t steps, const std::function<Volts(std::int64_t)>& volts,
          const std::function<void(GearedOdeArm&, std::int64_t)>& at_step = {}) {
  Trace t;
  t.angles_rad.push_back({arm.link_angle_rad(0), arm.link_angle_rad(1), arm.link_angle_rad(2)});
  for (std::int64_t k = 1; k <= steps; ++k) {
    if (at_step) at_step(arm, k);
    const Volts v = volts(k);
    t.last = arm.advance_to(seconds_at(k), v);
    if (!t.last) break;
    t.angles_rad.push_back({arm.link_angle_rad(0), arm.link_angle_rad(1), arm.link_angle_rad(2)});
  }
  return t;
}

// Largest |difference| over the trajectory, as a fraction of the largest excursion of any joint.
double relative_difference(const Trace& a, const Trace& b) {
  double diff = 0.0;
  double move = 0.0;
  for (std::size_t k = 0; k < a.angles_rad.size() && k < b.angles_rad.size(); ++k) {
    for (int j = 0; j < 3; ++j) {
      diff = std::max(diff, std::abs(a.angles_rad[k][j] - b.angles_rad[k][j]));
      move = std::max(move, std::abs(a.angles_rad[k][j] - a.angles_rad[0][j]));
    }
  }
  return diff / move;
}

TEST(GearedOdeArm, BuildsTheJacoAtHomeWithThreeDrivenJoints) {
  auto arm = make();
  ASSERT_TRUE(arm);
  ASSERT_EQ(arm->driven_joint_count(), 3u);
  EXPECT_EQ(arm->driven_joint_name(1), "j2n6s300_joint_2");
  EXPECT_DOUBLE_EQ(arm->gear_ratio(), 160.0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(arm->link_angle_rad(i), jaco::kHomePoseRad[i]);
    EXPECT_DOUBLE_EQ(arm->motor_state(i).angle_rad, 160.0 * jaco::kHomePoseRad[i]);
    EXPECT_LT(arm->coupling_ratio_bound(i), 0.5);
  }
  std::printf("home holding torques: %.4f %.4f %.4f N m; coupling ratio bounds %.3f %.3f %.3f\n",
              arm->gravity_torque_n_m(0), arm->gravity_torque_n_m(1), arm->gravity_torque_n_m(2),
              arm->coupling_ratio_bound(0), arm->coupling_ratio_bound(1),
              arm->coupling_ratio_bound(2));
  EXPECT_NEAR(arm->gravity_torque_n_m(0), 0.0, 1e-9);   // joint 1's axis is vertical
  EXPECT_GT(std::abs(arm->gravity_torque_n_m(1)), 5.0);
  EXPECT_GT(std::abs(arm->gravity_torque_n_m(2)), 2.0);
  EXPECT_LT(std::abs(arm->gravity_torque_n_m(1)), 80.0);   // inside the effort limits
  EXPECT_LT(std::abs(arm->gravity_torque_n_m(2)), 40.0);
}

TEST(GearedOdeArm, GravityCompensationHoldsTheArmAtRest) {
  auto arm = make();
  ASSERT_TRUE(arm);
  const Trace t = run(*arm, 1000, [](std::int64_t) { return Volts{0, 0, 0}; });
  ASSERT_TRUE(t.last) << t.last.reason;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(arm->link_angle_rad(i), jaco::kHomePoseRad[i], 1e-9) << i;
    // The drive torque ODE needs is the static holding torque (to 1e-5 of the largest one;
    // the constraint solve leaks a few µN·m between the hinge rows).
    EXPECT_NEAR(arm->drive_torque_n_m(i), arm->gravity_torque_n_m(i), 1e-4) << i;
  }
}

TEST(GearedOdeArm, WithoutCompensationTheArmSagsUnderGravity) {
  ArmOptions o;
  o.gravity_compensation = false;
  auto arm = make(o);
  ASSERT_TRUE(arm);
  const double tau = arm->gravity_torque_n_m(1);
  const Trace t = run(*arm, 500, [](std::int64_t) { return Volts{0, 0, 0}; });
  ASSERT_TRUE(t.last) << t.last.reason;
  // Falls opposite to the torque that would hold it, slowly (the motor brakes as a generator).
  EXPECT_LT((arm->link_angle_rad(1) - jaco::kHomePoseRad[1]) * tau, 0.0);
  EXPECT_LT(std::abs(arm->link_speed_rad_s(1)), 0.3);
  const ArmEnergyAccount e = arm->energy();
  EXPECT_LT(e.arm_mechanical_change_j(), 0.0);   // the arm loses potential energy
  EXPECT_LT(std::abs(e.residual_j()), 0.01 * std::abs(e.arm_mechanical_change_j()));
}

TEST(GearedOdeArm, LinkFollowsTheMotorThroughTheGear) {
  auto arm = make();
  ASSERT_TRUE(arm);
  double worst = 0.0;
  const Trace t = run(*arm, 2000, [&](std::int64_t) { return Volts{2.0, 2.0, -2.0}; });
  ASSERT_TRUE(t.last) << t.last.reason;
  for (std::size_t i = 0; i < 3; ++i)
    worst = std::max(worst,
                     std::abs(arm->link_angle_rad(i) - arm->motor_state(i).angle_rad / 160.0));
  std::printf("|ODE link angle - motor angle / N| after 2 s: %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(GearedOdeArm, HalvingTheCommunicationStepChangesTrajectoriesByLessThanATenthPercent) {
  struct Move {
    const char* name;
    Volts volts;
  };
  const std::array<Move, 3> moves = {{{"2 V on joint 2 (against gravity)", {0, 2, 0}},
                                      {"2 V on joint 1", {2, 0, 0}},
                                      {"2 V, 2 V, -2 V on joints 1-3", {2, 2, -2}}}};
  for (const Move& m : moves) {
    ArmOptions fine;
    fine.communication_step_s = 0.5e-3;
    auto coarse_arm = make();
    auto fine_arm = make(fine);
    ASSERT_TRUE(coarse_arm && fine_arm);
    const auto volts = [&](std::int64_t) { return m.volts; };
    const Trace coarse = run(*coarse_arm, 2000, volts);
    const Trace halved = run(*fine_arm, 2000, volts);
    ASSERT_TRUE(coarse.last) << coarse.last.reason;
    ASSERT_TRUE(halved.last) << halved.last.reason;
    const double rel = relative_difference(coarse, halved);
    std::printf("step halving, %s: max difference %.3g %% of the move\n", m.name, 100.0 * rel);
    EXPECT_LT(rel, 1e-3) << m.name;
  }
}

void expect_books_close(const ArmEnergyAccount& e, const char* what) {
  const double residual = e.residual_j();
  std::printf(
      "energy, %s: in %.4f J = motor stored %.4f + resistive %.4f + viscous %.4f + brake %.4f"
      " + gear %.4f + arm %.4f (kinetic %.4f) + held/brake %.4f + residual %.3g (%.3g %%);"
      " coupling mismatch %.3g J\n",
      what, e.electrical_input_j, e.motor_stored_change_j, e.motor_resistive_loss_j,
      e.motor_viscous_loss_j, e.motor_brake_loss_j, e.gear_loss_j, e.arm_mechanical_change_j(),
      e.arm_kinetic_j, -e.hold_work_on_links_j, residual,
      100.0 * residual / e.electrical_input_j, e.coupling_mismatch_j());
  EXPECT_LT(std::abs(residual), 0.01 * e.electrical_input_j) << what;
  EXPECT_GT(e.gear_loss_j, 0.0);
}

TEST(GearedOdeArm, EnergyInEqualsStoredPlusDissipatedWithinOnePercent) {
  {
    auto arm = make();
    ASSERT_TRUE(arm);
    const Trace t = run(*arm, 2000, [](std::int64_t) { return Volts{0, 2, 0}; });
    ASSERT_TRUE(t.last) << t.last.reason;
    const ArmEnergyAccount e = arm->energy();
    EXPECT_GT(e.arm_mechanical_change_j(), 0.0);   // lifted
    expect_books_close(e, "2 V on joint 2 for 2 s");
  }
  {
    // Reversing moves on all three joints, a brake engaged on joint 2 while it moves, no
    // gravity compensation (the gears are back-driven part of the time).
    ArmOptions o;
    o.gravity_compensation = false;
    auto arm = make(o);
    ASSERT_TRUE(arm);
    const auto volts = [](std::int64_t k) {
      const double s = (k / 400) % 2 == 0 ? 1.0 : -1.0;
      return Volts{3.0 * s, 4.0 - 2.0 * s, -3.0 * s};
    };
    const auto brakes = [](GearedOdeArm& a, std::int64_t k) {
      if (k == 900) a.set_braked(1, true);
      if (k == 1300) a.set_braked(1, false);
    };
    const Trace t = run(*arm, 2000, volts, brakes);
    ASSERT_TRUE(t.last) << t.last.reason;
    const ArmEnergyAccount e = arm->energy();
    EXPECT_GT(e.motor_brake_loss_j, 0.0);
    EXPECT_GT(-e.hold_work_on_links_j, 0.0);
    expect_books_close(e, "reversing moves, joint 2 braked 0.9-1.3 s, no compensation");
  }
}

TEST(GearedOdeArm, BrakeLocksTheJointAndStopsItsMotor) {
  auto arm = make();
  ASSERT_TRUE(arm);
  double locked = 0.0;
  const auto volts = [](std::int64_t) { return Volts{2, 2, 2}; };
  const auto brakes = [&](GearedOdeArm& a, std::int64_t k) {
    if (k == 500) {
      a.set_braked(1, true);
      locked = a.link_angle_rad(1);
    }
    if (k > 500 && k <= 1000) {
      EXPECT_NEAR(a.link_angle_rad(1), locked, 1e-9);
      EXPECT_EQ(a.motor_state(1).current_a, 0.0);
      EXPECT_EQ(a.link_speed_rad_s(1), 0.0);
    }
    if (k == 1000) a.set_braked(1, false);
  };
  const Trace t = run(*arm, 1500, volts, brakes);
  ASSERT_TRUE(t.last) << t.last.reason;
  EXPECT_GT(arm->link_angle_rad(1) - locked, 0.02);   // moving again after the release
  EXPECT_GT(arm->link_angle_rad(0) - jaco::kHomePoseRad[0], 0.1);   // joint 1 never stopped
}

TEST(GearedOdeArm, HeldWristJointsStayPut) {
  auto arm = make();
  ASSERT_TRUE(arm);
  const Trace t = run(*arm, 2000, [](std::int64_t k) {
    return k < 1000 ? Volts{4, 3, -4} : Volts{-4, -2, 4};
  });
  ASSERT_TRUE(t.last) << t.last.reason;
  double worst = 0.0;
  for (std::size_t i = 3; i < 6; ++i) {
    const auto q = arm->joint_angle_rad(jaco::kJointNames[i]);
    ASSERT_TRUE(q);
    worst = std::max(worst, std::abs(*q - jaco::kHomePoseRad[i]));
  }
  std::printf("held joints 4-6: largest drift %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-9);
}

// A small lowering voltage against the gear's standstill (gear_coupling.hpp). The old switch at
// 1e-6 rad/s between the driving form (inside) and the measured one stuck the link: lowering,
// the back-driven form leaves the compensation (made for the driving form) 0.36 V too strong, so
// the link stopped, switched forms and chattered at ±1e-4 rad/s with CVODE at 24 steps per
// 1 ms step (issue 16). With the band the link creeps down smoothly at the speed where the
// blended factor balances the voltage, and CVODE takes about one step per step.
TEST(GearedOdeArm, ASmallLoweringVoltageCreepsSmoothlyWithoutChattering) {
  auto arm = make();
  ASSERT_TRUE(arm);
  arm->set_braked(0, true);
  arm->set_braked(2, true);
  ASSERT_GT(arm->gravity_torque_n_m(1), 5.0);   // joint 2 holds the arm up: negative volts lower it
  long steps_at_1s = 0;
  double slowest = -1e9;
  double fastest = 1e9;
  const Trace t = run(*arm, 2000, [](std::int64_t) { return Volts{0, -0.1, 0}; }, [&](GearedOdeArm& a, std::int64_t k) {
    if (k == 1001) steps_at_1s = a.motor_solver_stats(1).steps;
    if (k > 1000) {
      slowest = std::max(slowest, a.link_speed_rad_s(1));
      fastest = std::min(fastest, a.link_speed_rad_s(1));
    }
  });
  ASSERT_TRUE(t.last) << t.last.reason;
  const long steps = arm->motor_solver_stats(1).steps - steps_at_1s;
  std::printf("-0.1 V on joint 2, second 2: link speed in [%.4g, %.4g] rad/s, %ld CVODE steps\n", fastest, slowest, steps);
  EXPECT_LT(slowest, 0.0);                          // moving down all the time
  EXPECT_LT(slowest - fastest, 0.1 * std::abs(fastest));   // smoothly
  EXPECT_LE(steps, 1100);                           // 1000 communication steps
}

// ArmOptions::step_only_what_moves (point 6 of geared_ode_arm.hpp): welding the held and braked
// joints, rebuilding at each brake change at rest and skipping the steps of a locked arm give
// the motion of the full articulated arm with every joint a servo, stepped at every step. Not
// bit for bit: ODE integrates a composite body's rotation in one piece (its gyroscopic term), so
// the two differ at the scheme's first order in h, and the difference halves with h.
TEST(GearedOdeArm, SteppingOnlyWhatMovesIsTheFullArmToFirstOrderInH) {
  // Joints 1 and 3 braked at the start; joint 2 moves up and settles; it is braked and the arm
  // waits locked; joint 1 is released and turns.
  const auto script = [](GearedOdeArm& a, std::int64_t k) {
    if (k == 1) {
      a.set_braked(0, true);
      a.set_braked(2, true);
    }
    if (k == 2001) a.set_braked(1, true);
    if (k == 2501) a.set_braked(0, false);
  };
  const auto volts = [](std::int64_t k) {
    if (k <= 500) return Volts{0, 2, 0};
    if (k > 2500 && k <= 3000) return Volts{-1.5, 0, 0};
    return Volts{0, 0, 0};
  };
  struct Pair {
    double angle_difference = 0.0;   // of the largest move
    ArmEnergyAccount lean, full;
  };
  const auto compare = [&](double h_s) {
    ArmOptions lean_options;
    lean_options.communication_step_s = h_s;
    ArmOptions full_options = lean_options;
    full_options.step_only_what_moves = false;
    auto lean = make(lean_options);
    auto full = make(full_options);
    Pair p;
    if (!lean || !full) return p;
    long steps_locked = 0;
    const auto lean_script = [&](GearedOdeArm& a, std::int64_t k) {
      script(a, k);
      if (k == 2101) steps_locked = a.motor_solver_stats(1).steps;
      if (k > 2101 && k <= 2500) {
        EXPECT_EQ(a.motor_solver_stats(1).steps, steps_locked) << k;   // locked at rest: not stepped
      }
    };
    // advance_to() every 1 ms in both; at h = 0.5 ms each call is two internal steps.
    const Trace a = run(*lean, 4000, volts, lean_script);
    const Trace b = run(*full, 4000, volts, script);
    EXPECT_TRUE(a.last && b.last) << a.last.reason << b.last.reason;
    p.angle_difference = relative_difference(a, b);
    p.lean = lean->energy();
    p.full = full->energy();
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(lean->drive_torque_n_m(i), full->drive_torque_n_m(i), 1e-4) << i;
    return p;
  };
  const Pair at_1ms = compare(1e-3);
  const Pair at_half = compare(0.5e-3);
  std::printf("welded and skipped vs full arm: largest angle difference %.3g of the largest move at h = 1 ms, %.3g at 0.5 ms\n",
              at_1ms.angle_difference, at_half.angle_difference);
  std::printf("electrical input %.9g vs %.9g J, mechanical change %.9g vs %.9g J, residual %.3g J\n", at_1ms.lean.electrical_input_j,
              at_1ms.full.electrical_input_j, at_1ms.lean.arm_mechanical_change_j(), at_1ms.full.arm_mechanical_change_j(),
              at_1ms.lean.residual_j());
  EXPECT_LT(at_1ms.angle_difference, 1e-4);
  EXPECT_LT(at_half.angle_difference, 0.6 * at_1ms.angle_difference);   // first order in h
  EXPECT_NEAR(at_1ms.lean.electrical_input_j, at_1ms.full.electrical_input_j, 1e-4 * at_1ms.full.electrical_input_j);
  EXPECT_NEAR(at_1ms.lean.arm_mechanical_change_j(), at_1ms.full.arm_mechanical_change_j(),
              1e-4 * std::abs(at_1ms.full.arm_mechanical_change_j()));
  EXPECT_LT(std::abs(at_1ms.lean.residual_j()), 0.01 * at_1ms.lean.electrical_input_j);
}

// OdeArticulatedArm::Options::locked_joints: a locked joint is welded at its angle (no hinge) and
// reports that angle, rate 0, no work, and the static holding torque; the arm's geometry and every
// joint's holding torque are those of the unlocked arm in the same pose.
TEST(OdeArticulatedArm, LockedJointsAreWeldedWithTheSameGeometryAndHoldingTorques) {
  auto robot = load_robot_description(jaco::default_urdf_path(), {});
  ASSERT_TRUE(robot) << robot.error;
  std::vector<double> q(robot.value->joints.size(), 0.0);
  for (std::size_t i = 0; i < jaco::kJointNames.size(); ++i) q[*robot.value->joint_index(jaco::kJointNames[i])] = jaco::kHomePoseRad[i];
  auto free_arm = OdeArticulatedArm::build(*robot.value, q, {});
  OdeArticulatedArm::Options locking;
  locking.locked_joints = {jaco::kJointNames[0], jaco::kJointNames[2], jaco::kJointNames[3], jaco::kJointNames[4], jaco::kJointNames[5]};
  auto locked_arm = OdeArticulatedArm::build(*robot.value, q, locking);
  ASSERT_TRUE(free_arm && locked_arm) << free_arm.error << locked_arm.error;
  const OdeArticulatedArm& a = **free_arm.value;
  const OdeArticulatedArm& b = **locked_arm.value;
  for (std::size_t i = 0; i < jaco::kJointNames.size(); ++i) {
    const std::size_t j = *robot.value->joint_index(jaco::kJointNames[i]);
    EXPECT_EQ(b.locked(j), i != 1) << i;
    EXPECT_EQ(b.position_rad(j), jaco::kHomePoseRad[i]) << i;
    const double tau = a.holding_torque_n_m(j);
    EXPECT_NEAR(b.holding_torque_n_m(j), tau, 1e-9 * std::max(1.0, std::abs(tau))) << i;
    if (b.locked(j)) {
      EXPECT_EQ(b.rate_rad_s(j), 0.0);
      EXPECT_EQ(b.last_step_work_j(j), 0.0);
      EXPECT_EQ(b.drive_torque_n_m(j), b.holding_torque_n_m(j));
      EXPECT_THROW((void)b.inertia_bound_kg_m2(j), std::logic_error);
    }
  }
  for (std::size_t l = 0; l < robot.value->links.size(); ++l) {
    const Eigen::Isometry3d pa = a.link_pose(l);
    const Eigen::Isometry3d pb = b.link_pose(l);
    EXPECT_LT((pa.matrix() - pb.matrix()).cwiseAbs().maxCoeff(), 1e-12) << robot.value->links[l].name;
  }
  // Link 1 (turned by the locked joint 1) joins the base: its weight leaves ODE's potential sum.
  EXPECT_LT(b.potential_energy_j(), a.potential_energy_j());
  OdeArticulatedArm::Options unknown;
  unknown.locked_joints = {"no_such_joint"};
  const auto refused = OdeArticulatedArm::build(*robot.value, q, unknown);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error.find("locked joint no_such_joint is not a moving joint"), std::string::npos) << refused.error;
}

TEST(GearedOdeArm, JointLimitFailsTheTrialWithItsReasonAndNoNaN) {
  ArmOptions o;
  o.initial_joint_angles_rad["j2n6s300_joint_3"] = 2.5;   // 0.15 rad below its upper limit
  auto arm = make(o);
  ASSERT_TRUE(arm);
  const Trace t = run(*arm, 3000, [](std::int64_t) { return Volts{0, 0, 6}; });
  ASSERT_FALSE(t.last.ok);
  std::printf("limit failure: %s\n", t.last.reason.c_str());
  EXPECT_NE(t.last.reason.find("joint j2n6s300_joint_3 reached its upper limit 2.65 rad at t = "),
            std::string::npos)
      << t.last.reason;
  EXPECT_TRUE(arm->failed());
  const double t_fail = arm->time_s();
  const Volts v{0, 0, 6};
  const StepResult again = arm->advance_to(t_fail + 0.001, v);
  EXPECT_FALSE(again.ok);
  EXPECT_EQ(again.reason, t.last.reason);
  EXPECT_EQ(arm->time_s(), t_fail);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(std::isfinite(arm->link_angle_rad(i)));
    EXPECT_TRUE(std::isfinite(arm->link_speed_rad_s(i)));
    EXPECT_TRUE(std::isfinite(arm->gravity_torque_n_m(i)));
  }
  EXPECT_TRUE(std::isfinite(arm->energy().residual_j()));
  // 6 V drives joint 3 at about 0.6 rad/s, under its 36°/s = 0.628 rad/s limit.
  EXPECT_FALSE(arm->limit_report(2).speed_limit_exceeded());
}

// Issue 17: an ODE step that explodes. ODE itself does not return a non-finite state (it aborts
// the process on a NaN orientation), so OdeArticulatedArm::step() refuses a servo rate beyond
// 1e4 rad/s before stepping (an absurd or NaN target), and undoes a step that leaves a body
// faster than 1e4 rad/s or m/s. Either way the reason is returned, the arm stays at its last
// good state, and a sound step goes on from it.
TEST(OdeArticulatedArm, AStepThatWouldExplodeIsRefusedOrUndoneWithItsReason) {
  auto robot = load_robot_description(jaco::default_urdf_path(), {});
  ASSERT_TRUE(robot) << robot.error;
  std::vector<double> q(robot.value->joints.size(), 0.0);
  for (std::size_t i = 0; i < jaco::kJointNames.size(); ++i) q[*robot.value->joint_index(jaco::kJointNames[i])] = jaco::kHomePoseRad[i];
  auto built = OdeArticulatedArm::build(*robot.value, q, {});
  ASSERT_TRUE(built) << built.error;
  OdeArticulatedArm& arm = **built.value;
  const std::size_t j2 = *robot.value->joint_index(jaco::kJointNames[1]);
  const std::size_t j3 = *robot.value->joint_index(jaco::kJointNames[2]);
  for (std::size_t i = 0; i < jaco::kJointNames.size(); ++i) arm.set_target_rad(*robot.value->joint_index(jaco::kJointNames[i]), jaco::kHomePoseRad[i]);
  ASSERT_EQ(arm.step(1e-3), std::nullopt);
  std::vector<Eigen::Matrix4d> poses;
  for (std::size_t l = 0; l < robot.value->links.size(); ++l) poses.push_back(arm.link_pose(l).matrix());
  const double q2 = arm.position_rad(j2), q3 = arm.position_rad(j3), energy = arm.kinetic_energy_j() + arm.potential_energy_j();
  // Refused: nothing changed, to the bit. Undone: the bodies restored from their snapshot (ODE
  // rebuilds the rotation from the restored quaternion: round-off).
  const auto expect_unchanged = [&](const std::string& what, double tolerance) {
    EXPECT_EQ(arm.position_rad(j2), q2) << what;
    EXPECT_EQ(arm.position_rad(j3), q3) << what;
    for (std::size_t l = 0; l < robot.value->links.size(); ++l)
      EXPECT_LE((arm.link_pose(l).matrix() - poses[l]).cwiseAbs().maxCoeff(), tolerance) << what << ": " << robot.value->links[l].name;
    EXPECT_NEAR(arm.kinetic_energy_j() + arm.potential_energy_j(), energy, tolerance) << what;
    EXPECT_TRUE(std::isfinite(arm.drive_torque_n_m(j2)) && std::isfinite(arm.rate_rad_s(j2))) << what;
  };

  for (const double target : {1e300, std::nan("")}) {
    arm.set_target_rad(j2, target);
    const auto why = arm.step(1e-3);
    ASSERT_TRUE(why.has_value()) << target;
    EXPECT_EQ(why->rfind("joint j2n6s300_joint_2 exploded: its servo was asked for ", 0), 0u) << *why;
    EXPECT_NE(why->find("beyond 10000 rad/s"), std::string::npos) << *why;
    expect_unchanged(std::to_string(target), 0.0);
  }
  // Each servo within its bound, but joints 2 and 3 (parallel axes, the URDF's pointing opposite
  // ways) add up: link 3 would turn at 18000 rad/s after the step.
  arm.set_target_rad(j2, q2 + 9.0);
  arm.set_target_rad(j3, q3 - 9.0);
  const auto why = arm.step(1e-3);
  ASSERT_TRUE(why.has_value());
  EXPECT_EQ(why->rfind("ODE step exploded: a body reached ", 0), 0u) << *why;
  expect_unchanged("two fast servos", 1e-12);

  arm.set_target_rad(j2, q2 + 1e-4);  // sound targets again: the arm steps on from its last state
  arm.set_target_rad(j3, q3);
  EXPECT_EQ(arm.step(1e-3), std::nullopt);
  EXPECT_NEAR(arm.position_rad(j2), q2 + 1e-4, 1e-6);
}

// Issue 17: the geared arm driven by an absurd armature voltage. Each size of it is caught at a
// different place, always with its reason and the time: the link's speed after the step (above
// 50 rad/s: "diverged"), the servo rate before the ODE step ("exploded"), or the motor's CVODE.
// The failure stays (a later step returns it), and no accessor returns a NaN or an infinity.
// An absurd gravity, whose constraint forces could overflow inside ODE, is refused when the arm is
// built.
TEST(OdeArticulatedArm, ABodyBeyondAnyArmsReachIsRefusedBeforeOdeStepsIt) {
  // tests/arm/data/far_mesh_link.urdf (from fuzz_urdf_loader): a mesh 2.2e44 m from its joint.
  // ODE's first step drove its quaternion to NaN and ODE's assertion in dNormalize4 called abort().
  auto robot = load_robot_description(std::string(BCISIM_SOURCE_DIR) + "/tests/arm/data/far_mesh_link.urdf", {});
  ASSERT_TRUE(robot) << robot.error;
  auto built = OdeArticulatedArm::build(*robot.value, std::vector<double>(robot.value->joints.size(), 0.0), {});
  ASSERT_FALSE(built);
  EXPECT_NE(built.error.find("far_mesh_link.urdf: link far: its centre of mass is 2.2"), std::string::npos) << built.error;
  EXPECT_NE(built.error.find(" m from the root, beyond 1000 m (not an arm ODE can step)"), std::string::npos) << built.error;
}

TEST(OdeLibrary, AnOdeInternalErrorIsAnExceptionNotAnAbort) {
  // The same assertion as the finding above, raised directly: ODE's handlers would print it and
  // call abort(); the ones OdeLibrary installs throw OdeError, which OdeArticulatedArm::step
  // returns as "ODE step failed: ..." (and build() as "ODE refused the arm: ...").
  const OdeLibrary library;
  ASSERT_TRUE(library.ok());
  dVector4 zero = {0.0, 0.0, 0.0, 0.0};
  try {
    dNormalize4(zero);
    FAIL() << "no OdeError";
  } catch (const OdeError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("ODE error ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("Normalize4"), std::string::npos) << e.what();
  }
}

TEST(GearedOdeArm, AnExplodingArmFailsWithItsReasonAndNoNaN) {
  struct Case {
    double volts;
    const char* reason;
  };
  for (const Case& c : {Case{1e5, "joint j2n6s300_joint_1 diverged (link speed "}, Case{1e12, "joint j2n6s300_joint_1 exploded: its servo was asked for "},
                        Case{1e100, "driven joint j2n6s300_joint_1: motor: CV_"}}) {
    SCOPED_TRACE(c.volts);
    auto arm = make();
    ASSERT_TRUE(arm);
    const Trace t = run(*arm, 200, [&c](std::int64_t) { return Volts{c.volts, 0, 0}; });
    ASSERT_FALSE(t.last.ok);
    std::printf("%g V: %s\n", c.volts, t.last.reason.c_str());
    EXPECT_EQ(t.last.reason.rfind(c.reason, 0), 0u) << t.last.reason;
    EXPECT_NE(t.last.reason.find(" at t = "), std::string::npos) << t.last.reason;
    EXPECT_TRUE(arm->failed());
    EXPECT_EQ(arm->failure_reason(), t.last.reason);
    const StepResult again = arm->advance_to(arm->time_s() + 0.001, Volts{0, 0, 0});
    EXPECT_FALSE(again.ok);
    EXPECT_EQ(again.reason, t.last.reason);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_TRUE(std::isfinite(arm->link_angle_rad(i))) << i;
      EXPECT_TRUE(std::isfinite(arm->link_speed_rad_s(i))) << i;
      EXPECT_TRUE(std::isfinite(arm->gravity_torque_n_m(i))) << i;
      EXPECT_TRUE(std::isfinite(arm->motor_state(i).current_a)) << i;
      EXPECT_TRUE(std::isfinite(arm->motor_state(i).speed_rad_s)) << i;
    }
    const ArmEnergyAccount e = arm->energy();
    int k = 0;
    for (const double v : {e.electrical_input_j, e.motor_resistive_loss_j, e.motor_viscous_loss_j, e.motor_stored_change_j, e.motor_brake_loss_j,
                           e.motor_load_work_j, e.gear_loss_j, e.gear_output_work_j, e.drive_work_on_links_j, e.hold_work_on_links_j,
                           e.arm_kinetic_j, e.arm_potential_j, e.arm_initial_mechanical_j, e.residual_j()})
      EXPECT_TRUE(std::isfinite(v)) << "energy term " << k++ << ": " << v;
  }
  ArmOptions heavy;
  heavy.gravity_m_s2 = 1e300;
  const auto refused = GearedOdeArm::create(heavy);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error.find("gravity 1e+300 m/s^2 is beyond 1000 m/s^2 (its constraint forces could overflow inside ODE)"), std::string::npos) << refused.error;
}

TEST(GearedOdeArm, SpeedLimitIsCountedNotAFailure) {
  auto arm = make();
  ASSERT_TRUE(arm);
  const Trace t = run(*arm, 1500, [](std::int64_t) { return Volts{7.5, 0, 0}; });
  ASSERT_TRUE(t.last) << t.last.reason;
  const JointLimitReport r = arm->limit_report(0);
  EXPECT_TRUE(r.speed_limit_exceeded());
  EXPECT_GT(r.peak_speed_rad_s, 36.0 * 3.14159265358979 / 180.0);
  EXPECT_FALSE(arm->limit_report(1).speed_limit_exceeded());
  EXPECT_GT(arm->limit_report(1).peak_torque_n_m, 5.0);   // it holds the arm up
}

TEST(GearedOdeArm, TwoIdenticalRunsAreBitIdentical) {
  const auto volts = [](std::int64_t k) {
    return Volts{std::sin(0.003 * static_cast<double>(k)) * 3.0, 2.0, -1.5};
  };
  const auto brakes = [](GearedOdeArm& a, std::int64_t k) {
    if (k == 700) a.set_braked(2, true);
    if (k == 900) a.set_braked(2, false);
  };
  auto a = make();
  auto b = make();
  ASSERT_TRUE(a && b);
  const Trace ta = run(*a, 1500, volts, brakes);
  const Trace tb = run(*b, 1500, volts, brakes);
  ASSERT_TRUE(ta.last && tb.last);
  ASSERT_EQ(ta.angles_rad.size(), tb.angles_rad.size());
  for (std::size_t k = 0; k < ta.angles_rad.size(); ++k)
    for (int j = 0; j < 3; ++j) ASSERT_EQ(ta.angles_rad[k][j], tb.angles_rad[k][j]);
  EXPECT_EQ(a->energy().residual_j(), b->energy().residual_j());
  EXPECT_EQ(a->link_speed_rad_s(0), b->link_speed_rad_s(0));
}

TEST(GearedOdeArm, RefusesOptionsItCannotSimulate) {
  {
    ArmOptions o;
    o.gear_ratio = 5.0;   // J_m N² = 0.016 kg m²: the arm would dominate the motor
    auto arm = GearedOdeArm::create(o);
    ASSERT_FALSE(arm);
    EXPECT_NE(arm.error.find("too heavy for the explicit"), std::string::npos) << arm.error;
  }
  {
    ArmOptions o;
    o.urdf_path = "/nonexistent/bcisim/jaco.urdf";
    auto arm = make_arm_plant(o);
    ASSERT_FALSE(arm);
    EXPECT_NE(arm.error.find("/nonexistent/bcisim/jaco.urdf"), std::string::npos) << arm.error;
  }
  {
    ArmOptions o;
    o.driven_joints = {"j2n6s300_joint_1", "j2n6s300_joint_9"};
    auto arm = GearedOdeArm::create(o);
    ASSERT_FALSE(arm);
    EXPECT_NE(arm.error.find("j2n6s300_joint_9"), std::string::npos) << arm.error;
  }
  {
    ArmOptions o;
    o.initial_joint_angles_rad["j2n6s300_joint_2"] = 2.4;   // beyond +-2.35
    auto arm = GearedOdeArm::create(o);
    ASSERT_FALSE(arm);
    EXPECT_NE(arm.error.find("j2n6s300_joint_2"), std::string::npos) << arm.error;
  }
  {
    ArmOptions o;
    o.gear_efficiency = 1.2;
    EXPECT_FALSE(GearedOdeArm::create(o));
  }
}

// ODE is initialised by the first arm alive and closed after the last one (OdeLibrary): arms
// built and dropped in any order keep working.
TEST(GearedOdeArm, OdeLibraryOutlivesEveryArmThatUsesIt) {
  const std::vector<double> volts{1.0, 1.0, 1.0};
  auto first = make();
  auto second = make();
  ASSERT_TRUE(first && second);
  ASSERT_TRUE(first->advance_to(0.001, volts));
  first.reset();   // second still holds the library
  for (std::int64_t k = 1; k <= 10; ++k) ASSERT_TRUE(second->advance_to(seconds_at(k), volts));
  second.reset();  // the last one: dCloseODE
  auto third = make();   // dInitODE2 again
  ASSERT_TRUE(third);
  for (std::int64_t k = 1; k <= 10; ++k) ASSERT_TRUE(third->advance_to(seconds_at(k), volts));
}

// The ODE arm on a URDF whose moving link gets its mass from a mesh (tests/arm/data): a box
// pendulum held by gravity compensation, its holding torque m g x_com.
TEST(GearedOdeArm, BuildsOnMeshMassAndHoldsIt) {
  ArmOptions o;
  o.urdf_path = std::string(BCISIM_SOURCE_DIR) + "/tests/arm/data/mesh_links.urdf";
  o.driven_joints = {"pendulum"};
  o.initial_joint_angles_rad = {{"pendulum", 0.3}};
  o.gear_ratio = 400.0;   // the 6 kg box needs more reduction than the Jaco's 160
  auto arm = make(o);
  ASSERT_TRUE(arm);
  const auto pose = arm->link_pose("from_mesh");
  ASSERT_TRUE(pose);
  // COM of the box in the link frame (collision origin: 0.2 m along x, 90° about z).
  const Eigen::Vector3d com_link(0.2 - 0.1, 0.05, 0.15);
  const Eigen::Vector3d com_world = *pose * com_link;
  const double expected = -(com_world - pose->translation()).cross(Eigen::Vector3d(0, 0, -6.0 * 9.80665)).y();
  EXPECT_NEAR(arm->gravity_torque_n_m(0), expected, 1e-9);
  std::vector<double> v{0.0};
  for (std::int64_t k = 1; k <= 500; ++k) ASSERT_TRUE(arm->advance_to(seconds_at(k), v));
  EXPECT_NEAR(arm->link_angle_rad(0), 0.3, 1e-9);
}

}  // namespace
}  // namespace bcisim::arm
