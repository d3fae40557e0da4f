#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/kernel/simulator.hpp"

using bcisim::kernel::EventId;
using bcisim::kernel::Phase;
using bcisim::kernel::Simulator;
using bcisim::kernel::Time;

TEST(Simulator, TiesRunFirstInFirstOut) {
  Simulator sim;
  std::vector<int> order;
  const Time t = Time::from_ms(5);
  for (int i = 0; i < 100; ++i) sim.schedule(t, Phase::control, [&order, i] { order.push_back(i); });
  sim.run_until(Time::from_s(1));
  ASSERT_EQ(order.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(order[i], i);
}

TEST(Simulator, PhaseOrderInsideOneInstant) {
  Simulator sim;
  std::vector<Phase> order;
  const Time t = Time::from_ms(1);
  // Inserted in reverse phase order on purpose.
  for (Phase p : {Phase::record, Phase::control, Phase::decode, Phase::eeg, Phase::perception, Phase::physics}) {
    sim.schedule(t, p, [&order, p] { order.push_back(p); });
  }
  sim.run_until(t);
  const std::vector<Phase> expected{Phase::physics, Phase::perception, Phase::eeg,
                                    Phase::decode,  Phase::control,    Phase::record};
  EXPECT_EQ(order, expected);
}

TEST(Simulator, TimeOrderBeatsPhaseAndInsertion) {
  Simulator sim;
  std::vector<std::string> order;
  sim.schedule(Time::from_ms(2), Phase::physics, [&] { order.push_back("2ms physics"); });
  sim.schedule(Time::from_ms(1), Phase::record, [&] { order.push_back("1ms record"); });
  sim.schedule(Time::from_ms(1), Phase::physics, [&] { order.push_back("1ms physics"); });
  sim.run_until(Time::from_ms(10));
  EXPECT_EQ(order, (std::vector<std::string>{"1ms physics", "1ms record", "2ms physics"}));
}

TEST(Simulator, TenMillionPeriodsLandExactlyOnOffsetPlusNPeriod) {
  Simulator sim;
  const Time offset = Time::from_ns(333);
  const Time period = Time::from_us(1);  // 1 µs: 10^7 periods = 10 s
  std::int64_t n = 0;
  std::int64_t mismatches = 0;
  sim.schedule_every(period, offset, Phase::physics, [&] {
    if (sim.now().ns() != offset.ns() + n * period.ns()) ++mismatches;
    ++n;
  });
  const std::int64_t kPeriods = 10'000'000;
  sim.run_until(offset + period * (kPeriods - 1));
  EXPECT_EQ(n, kPeriods);
  EXPECT_EQ(mismatches, 0);
  // The same interval accumulated in double precision would have drifted: show the contrast, so
  // the test documents why time is integral.
  double t = offset.seconds();
  for (std::int64_t i = 1; i < kPeriods; ++i) t += 1e-6;
  EXPECT_NE(t, (offset + period * (kPeriods - 1)).seconds());
}

TEST(Simulator, CancelOneShotAndPeriodic) {
  Simulator sim;
  int one_shot = 0;
  int periodic = 0;
  const EventId a = sim.schedule(Time::from_ms(5), Phase::control, [&] { ++one_shot; });
  const EventId p = sim.schedule_every(Time::from_ms(1), Time::from_ms(0), Phase::physics, [&] { ++periodic; });
  EXPECT_TRUE(sim.cancel(a));
  EXPECT_FALSE(sim.cancel(a));  // already cancelled
  sim.schedule(Time::from_us(3500), Phase::control, [&] { EXPECT_TRUE(sim.cancel(p)); });
  sim.run_until(Time::from_ms(20));
  EXPECT_EQ(one_shot, 0);
  EXPECT_EQ(periodic, 4);  // 0, 1, 2, 3 ms; cancelled at 3.5 ms
  EXPECT_FALSE(sim.cancel(EventId{}));
}

TEST(Simulator, PeriodicEventCanCancelItself) {
  Simulator sim;
  int count = 0;
  EventId id;
  id = sim.schedule_every(Time::from_ms(10), Time::from_ms(10), Phase::control, [&] {
    if (++count == 3) sim.cancel(id);
  });
  sim.run_until(Time::from_s(1));
  EXPECT_EQ(count, 3);
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(Simulator, StaleHandleDoesNotCancelAReusedSlot) {
  Simulator sim;
  int ran = 0;
  const EventId first = sim.schedule(Time::from_ms(1), Phase::control, [] {});
  sim.run_until(Time::from_ms(1));  // first ran; its slot is free
  sim.schedule(Time::from_ms(2), Phase::control, [&] { ++ran; });  // reuses the slot
  EXPECT_FALSE(sim.cancel(first));
  sim.run_until(Time::from_ms(3));
  EXPECT_EQ(ran, 1);
}

TEST(Simulator, EventsScheduledFromActionsRunInOrder) {
  Simulator sim;
  std::vector<std::int64_t> times;
  int links = 0;
  std::function<void()> chain = [&] {
    times.push_back(sim.now().ns());
    if (++links < 5) sim.schedule(sim.now() + Time::from_ms(1), Phase::control, chain);
  };
  sim.schedule(Time::from_ms(0), Phase::control, chain);
  // An event scheduled at now() from inside an action, in a later phase, still runs this instant.
  sim.schedule(Time::from_ms(2), Phase::physics, [&] { sim.schedule(sim.now(), Phase::record, [&] { times.push_back(-1); }); });
  sim.run_until(Time::from_ms(100));
  EXPECT_EQ(times, (std::vector<std::int64_t>{0, 1'000'000, 2'000'000, -1, 3'000'000, 4'000'000}));
}

TEST(Simulator, RunUntilAdvancesNowAndStopReturnsEarly) {
  Simulator sim;
  sim.run_until(Time::from_ms(7));
  EXPECT_EQ(sim.now(), Time::from_ms(7));
  int after_stop = 0;
  sim.schedule(Time::from_ms(8), Phase::control, [&] { sim.stop(); });
  sim.schedule(Time::from_ms(9), Phase::control, [&] { ++after_stop; });
  sim.run_until(Time::from_ms(20));
  EXPECT_TRUE(sim.stopped());
  EXPECT_EQ(sim.now(), Time::from_ms(8));
  EXPECT_EQ(after_stop, 0);
  sim.run_until(Time::from_ms(20));  // resumes
  EXPECT_EQ(after_stop, 1);
  EXPECT_EQ(sim.now(), Time::from_ms(20));
}

TEST(Simulator, SchedulingInThePastIsAnError) {
  Simulator sim;
  sim.run_until(Time::from_ms(5));
  EXPECT_THROW(sim.schedule(Time::from_ms(4), Phase::control, [] {}), std::logic_error);
  EXPECT_THROW(sim.schedule_every(Time{}, Time::from_ms(6), Phase::control, [] {}), std::logic_error);
}
