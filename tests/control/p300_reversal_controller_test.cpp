// P300-reversal controller (Section II.C pseudo-code, eq. (11)).
#include <gtest/gtest.h>

#include <cmath>

#include "models/control/movement_metrics.hpp"
#include "models/control/rakshit2020/p300_reversal_controller.hpp"
#include "tests/control/tick.hpp"

namespace bcisim::control {
namespace {

using test_support::first_tick_at_or_after;
using test_support::kinds;
using test_support::kStepS;
using test_support::tick_s;

using Kinds = std::vector<std::string>;

TEST(P300Reversal, ContinuousDecayIsEq11AtEveryTick) {
  P300ReversalController c;  // v0 = 4 V, lambda = 0.5 /s, epsilon = 0.1 V
  c.begin_movement(0.0, 0.3);
  EXPECT_EQ(c.voltage_v(tick_s(0), 0.3), 0.0);  // selected, no MI yet
  const double t0 = 0.2505;                     // MI decision between two ticks
  for (std::int64_t k = 1; tick_s(k) < t0; ++k) EXPECT_EQ(c.voltage_v(tick_s(k), 0.3), 0.0);
  c.on_mi_direction(t0, Rotation::kClockwise);
  for (std::int64_t k = first_tick_at_or_after(t0); tick_s(k) < 5.0; ++k) {
    const double t = tick_s(k);
    EXPECT_DOUBLE_EQ(c.voltage_v(t, 0.3), 4.0 * std::exp(-0.5 * (t - t0))) << "t = " << t;
  }
  EXPECT_FALSE(c.finished());
  const auto events = c.take_events();
  ASSERT_EQ(kinds(events), (Kinds{"begin", "motion_start"}));
  EXPECT_EQ(events[1].t_s, t0);
  EXPECT_EQ(events[1].field("direction"), 1.0);
  EXPECT_EQ(events[1].field("speed_v"), 4.0);
  EXPECT_EQ(events[0].field("start_angle_rad"), 0.3);
  EXPECT_TRUE(c.take_events().empty());  // taken
}

TEST(P300Reversal, EveryP300FlipsTheSignAndTheEnvelopeContinues) {
  P300ReversalController c;
  c.begin_movement(0.0, 0.0);
  c.on_mi_direction(0.0, Rotation::kCounterClockwise);
  const double p1 = 1.2345, p2 = 2.5;
  for (std::int64_t k = 0; tick_s(k) < 4.0; ++k) {
    const double t = tick_s(k);
    if (k == first_tick_at_or_after(p1)) c.on_p300(p1);
    if (k == first_tick_at_or_after(p2)) c.on_p300(p2);
    const double s = t < p1 ? -1.0 : (t < p2 ? 1.0 : -1.0);
    EXPECT_DOUBLE_EQ(c.voltage_v(t, 0.0), s * 4.0 * std::exp(-0.5 * t)) << "t = " << t;
  }
  EXPECT_EQ(c.reversal_count(), 2);
  const auto events = c.take_events();
  ASSERT_EQ(kinds(events), (Kinds{"begin", "motion_start", "reversal", "reversal"}));
  EXPECT_EQ(events[2].t_s, p1);
  EXPECT_EQ(events[2].field("direction"), 1.0);
  EXPECT_EQ(events[2].field("index"), 1.0);
  EXPECT_DOUBLE_EQ(*events[2].field("speed_v"), 4.0 * std::exp(-0.5 * p1));
  EXPECT_EQ(events[3].field("direction"), -1.0);
  EXPECT_EQ(events[3].field("index"), 2.0);
}

TEST(P300Reversal, StopsBelowEpsilonWithinOneTickOfTheAnalyticTime) {
  for (const double lambda : {0.1, 0.5, 1.0}) {  // Table X
    P300ReversalParams p;
    p.lambda_per_s = lambda;
    p.max_duration_s = 100.0;
    P300ReversalController c(p);
    const double t0 = 0.7;
    c.begin_movement(0.5, 0.0);
    c.on_mi_direction(t0, Rotation::kClockwise);
    const double t_stop = t0 + std::log(p.v0_v / p.epsilon_v) / lambda;
    std::int64_t k = first_tick_at_or_after(t0);
    while (c.voltage_v(tick_s(k), 0.0) != 0.0) ++k;
    EXPECT_TRUE(c.finished());
    EXPECT_GE(tick_s(k), t_stop - 1e-12);
    EXPECT_LE(tick_s(k), t_stop + kStepS);
    for (int j = 1; j < 100; ++j) EXPECT_EQ(c.voltage_v(tick_s(k + j), 0.0), 0.0);
    const auto events = c.take_events();
    ASSERT_EQ(events.back().kind, "stop");
    EXPECT_EQ(events.back().t_s, tick_s(k));
    EXPECT_LT(*events.back().field("speed_v"), p.epsilon_v);
  }
}

TEST(P300Reversal, PerCrossingDecayIsConstantBetweenReversals) {
  P300ReversalParams p;
  p.decay = DecayMode::kPerCrossing;
  P300ReversalController c(p);
  c.begin_movement(0.0, 0.0);
  const double t0 = 0.5, p1 = 2.0, p2 = 2.75;
  c.on_mi_direction(t0, Rotation::kClockwise);
  const double s1 = 4.0 * std::exp(-0.5 * (p1 - t0));
  const double s2 = s1 * std::exp(-0.5 * (p2 - p1));
  for (std::int64_t k = first_tick_at_or_after(t0); tick_s(k) < 4.0; ++k) {
    const double t = tick_s(k);
    if (k == first_tick_at_or_after(p1)) c.on_p300(p1);
    if (k == first_tick_at_or_after(p2)) c.on_p300(p2);
    const double expected = t < p1 ? 4.0 : (t < p2 ? -s1 : s2);
    EXPECT_DOUBLE_EQ(c.voltage_v(t, 0.0), expected) << "t = " << t;
  }
  // Without a further P300 the speed stays (the time limit is the safety).
  EXPECT_DOUBLE_EQ(c.voltage_v(30.0, 0.0), s2);
  EXPECT_FALSE(c.finished());
}

TEST(P300Reversal, PerCrossingWithFixedIntervalAndItsStop) {
  P300ReversalParams p;
  p.decay = DecayMode::kPerCrossing;
  p.per_crossing_dt_s = 1.0;  // Section IV: dT = 1 s; e^{-lambda} per reversal
  P300ReversalController c(p);
  c.begin_movement(0.0, 0.0);
  c.on_mi_direction(0.0, Rotation::kClockwise);
  double t = 0.1;
  double speed = 4.0;
  double s = 1.0;
  // 4 e^{-0.5 n} < 0.1 first for n = 8 (ln 40 / 0.5 = 7.38).
  for (int n = 1; n <= 7; ++n) {
    c.on_p300(t);
    speed *= std::exp(-0.5);
    s = -s;
    EXPECT_DOUBLE_EQ(c.voltage_v(t + 0.0005, 0.0), s * speed) << "n = " << n;
    t += 0.1;
  }
  c.on_p300(t);
  EXPECT_EQ(c.voltage_v(t + 0.0005, 0.0), 0.0);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.take_events().back().kind, "stop");
}

TEST(P300Reversal, ReversalPauseHoldsZeroThenReverses) {
  P300ReversalParams p;
  p.reversal_pause_s = 0.2;
  P300ReversalController c(p);
  c.begin_movement(0.0, 0.0);
  c.on_mi_direction(0.0, Rotation::kClockwise);
  const double p1 = 1.0;
  for (std::int64_t k = 0; tick_s(k) < 2.0; ++k) {
    const double t = tick_s(k);
    if (k == first_tick_at_or_after(p1)) c.on_p300(p1);
    const double envelope = 4.0 * std::exp(-0.5 * t);  // the decay goes on during the pause
    const double expected = t < p1 ? envelope : (t < p1 + 0.2 ? 0.0 : -envelope);
    EXPECT_DOUBLE_EQ(c.voltage_v(t, 0.0), expected) << "t = " << t;
  }
  const auto events = c.take_events();
  ASSERT_EQ(kinds(events), (Kinds{"begin", "motion_start", "reversal", "pause"}));
  EXPECT_EQ(events[3].field("duration_s"), 0.2);
}

TEST(P300Reversal, LateMiAndEarlyP300AreIgnored) {
  P300ReversalController c;
  c.on_mi_direction(0.0, Rotation::kClockwise);  // before the link is selected
  EXPECT_EQ(c.voltage_v(0.0, 0.0), 0.0);
  c.begin_movement(1.0, 0.0);
  c.on_p300(1.1);                                 // nothing to reverse yet
  c.on_mi_direction(1.5, Rotation::kClockwise);
  c.on_mi_direction(1.8, Rotation::kCounterClockwise);  // MI once per link (Section VIII)
  c.on_mi_rest(1.9);
  c.on_errp(1.95);
  EXPECT_DOUBLE_EQ(c.voltage_v(2.0, 0.0), 4.0 * std::exp(-0.5 * 0.5));
  EXPECT_EQ(c.reversal_count(), 0);
  const auto events = c.take_events();
  ASSERT_EQ(kinds(events), (Kinds{"mi_ignored", "begin", "p300_ignored", "motion_start", "mi_ignored"}));
  EXPECT_EQ(events[4].field("direction"), -1.0);
}

TEST(P300Reversal, TimeLimitStopsFromTheLinkSelection) {
  P300ReversalParams p;
  p.max_duration_s = 3.0;
  P300ReversalController c(p);
  c.begin_movement(10.0, 0.0);  // MI never comes
  EXPECT_EQ(c.voltage_v(12.999, 0.0), 0.0);
  EXPECT_FALSE(c.finished());
  EXPECT_EQ(c.voltage_v(13.0, 0.0), 0.0);
  EXPECT_TRUE(c.finished());
  EXPECT_EQ(c.take_events().back().kind, "timeout");
  // begin_movement() starts a new movement.
  c.begin_movement(20.0, 0.0);
  c.on_mi_direction(20.0, Rotation::kClockwise);
  EXPECT_DOUBLE_EQ(c.voltage_v(20.0, 0.0), 4.0);
  EXPECT_FALSE(c.finished());
}

TEST(P300Reversal, InvalidParametersAreRejected) {
  P300ReversalParams p;
  EXPECT_TRUE(validation_error(p).empty());
  p.lambda_per_s = 0.0;
  EXPECT_NE(validation_error(p).find("lambda_per_s"), std::string::npos);
  EXPECT_THROW(P300ReversalController{p}, std::invalid_argument);
  p = {};
  p.epsilon_v = 5.0;  // above v0: would never move
  EXPECT_NE(validation_error(p).find("epsilon_v"), std::string::npos);
  p = {};
  p.v0_v = std::nan("");
  EXPECT_FALSE(validation_error(p).empty());
  p = {};
  p.reversal_pause_s = -1.0;
  EXPECT_FALSE(validation_error(p).empty());
}

// Closed loop through a simulated observer: an integrator link, a P300 delivered a fixed delay
// after each crossing of the target. The link ends near the target with a decaying overshoot.
TEST(P300Reversal, ClosedLoopWithDelayedP300SettlesNearTheTarget) {
  P300ReversalController c;
  test_support::IntegratorLink link{0.1, 0.0};  // reach 0.1 * v0 / lambda = 0.8 rad
  const double target = 0.4, delay_s = 0.45;
  c.begin_movement(0.0, link.angle_rad);
  c.on_mi_direction(0.3, Rotation::kClockwise);
  std::vector<double> t_trace, a_trace, pending;
  for (std::int64_t k = 0; !c.finished() && k < 60'000; ++k) {
    const double t = tick_s(k);
    while (!pending.empty() && pending.front() <= t) {
      c.on_p300(pending.front());
      pending.erase(pending.begin());
    }
    const double before = link.angle_rad;
    link.advance(c.voltage_v(t, link.angle_rad), kStepS);
    t_trace.push_back(t);
    a_trace.push_back(before);
    if ((before - target) * (link.angle_rad - target) < 0.0) pending.push_back(t + delay_s);
  }
  ASSERT_TRUE(c.finished());
  MovementSpec spec{0.0, target, 0.0, 30.0, 0.02};
  const MovementMetrics m = movement_metrics(t_trace, a_trace, spec);
  EXPECT_GE(m.crossing_count(), 3u);
  EXPECT_EQ(std::size_t(c.reversal_count()), m.crossing_count());
  EXPECT_GT(m.overshoot_pct, 0.0);
  EXPECT_LT(m.ess_pct, 10.0);
}

// controller.voltage_output: continuous (issue 16): the command as the function of time it is.
// At every tick the function gives what voltage_v() commands; it is one function from the motion
// start to the first reversal, another after it, 0 in a pause, and none before the motion or
// after the stop.
TEST(P300Reversal, ContinuousVoltageIsTheTickVoltageAsOneFunctionPerPiece) {
  P300ReversalParams params;
  params.reversal_pause_s = 0.3;
  P300ReversalController c(params);
  c.begin_movement(0.0, 0.0);
  EXPECT_FALSE(c.continuous_voltage(0.1));   // armed: no motion yet
  const double t0 = 0.2505;
  c.on_mi_direction(t0, Rotation::kClockwise);
  const auto first = c.continuous_voltage(t0);
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, (plant::VoltageProfile{4.0, 0.5, t0}));   // eq. (11): s v0 exp(-lambda (t - t0))
  const double p1 = 1.5;
  bool reversed = false;
  for (std::int64_t k = first_tick_at_or_after(t0); !c.finished() && tick_s(k) < 20.0; ++k) {
    const double t = tick_s(k);
    if (!reversed && t >= p1) {
      c.on_p300(p1);
      reversed = true;
    }
    const auto f = c.continuous_voltage(t);
    const double v = c.voltage_v(t, 0.0);
    if (c.finished()) {
      EXPECT_EQ(v, 0.0);
      break;
    }
    ASSERT_TRUE(f) << t;
    EXPECT_DOUBLE_EQ(f->at(t), v) << "t = " << t;
    if (!reversed) {
      EXPECT_EQ(*f, *first) << t;
    } else if (t < p1 + 0.3) {
      EXPECT_EQ(*f, plant::VoltageProfile::constant(0.0)) << t;   // the pause
    } else {
      EXPECT_EQ(*f, (plant::VoltageProfile{-4.0, 0.5, t0})) << t;   // reversed, the same envelope
    }
  }
  EXPECT_TRUE(c.finished());
  EXPECT_FALSE(c.continuous_voltage(20.0));   // stopped
}

}  // namespace
}  // namespace bcisim::control
