#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "engine/kernel/event_log.hpp"
#include "engine/kernel/random.hpp"
#include "engine/kernel/simulator.hpp"

using namespace bcisim::kernel;

TEST(EventLog, JsonLineFormat) {
  EventLog log;
  log.record(Time::from_ms(100), "stimulus", "voltage_step", {{"voltage_v", 1.0}, {"link", 2}, {"ok", true}, {"note", "a \"q\"\n"}});
  log.record(Time::from_ms(200), "x", "y", {{"v", 0.1}, {"bad", std::nan("")}});
  std::ostringstream out;
  log.write_jsonl(out);
  EXPECT_EQ(out.str(),
            "{\"t_ns\":100000000,\"source\":\"stimulus\",\"kind\":\"voltage_step\",\"voltage_v\":1,\"link\":2,"
            "\"ok\":true,\"note\":\"a \\\"q\\\"\\n\"}\n"
            "{\"t_ns\":200000000,\"source\":\"x\",\"kind\":\"y\",\"v\":0.1,\"bad\":null}\n");
}

TEST(EventLog, WrittenInTimeOrderStableForTies) {
  EventLog log;
  log.record(Time::from_ms(5), "a", "first");
  log.record(Time::from_ms(3), "b", "late_record_of_earlier_event");
  log.record(Time::from_ms(5), "c", "second");
  std::ostringstream out;
  log.write_jsonl(out);
  EXPECT_EQ(out.str(),
            "{\"t_ns\":3000000,\"source\":\"b\",\"kind\":\"late_record_of_earlier_event\"}\n"
            "{\"t_ns\":5000000,\"source\":\"a\",\"kind\":\"first\"}\n"
            "{\"t_ns\":5000000,\"source\":\"c\",\"kind\":\"second\"}\n");
  EXPECT_EQ(log.records()[0].kind, "first");  // records() keeps record order
}

TEST(EventLog, NumbersRoundTrip) {
  EventLog log;
  const double v = 0.1 + 0.2;  // 0.30000000000000004
  log.record(Time{}, "s", "k", {{"v", v}});
  const std::string line = EventLog::to_json_line(log.records()[0]);
  const auto pos = line.find("\"v\":") + 4;
  EXPECT_EQ(std::stod(line.substr(pos, line.size() - pos - 1)), v);
}

TEST(EventLog, SelectByKindAndSource) {
  EventLog log;
  log.record(Time::from_ms(1), "a", "crossing");
  log.record(Time::from_ms(2), "b", "crossing");
  log.record(Time::from_ms(3), "a", "stop");
  EXPECT_EQ(log.select("crossing").size(), 2u);
  EXPECT_EQ(log.select("crossing", "b").size(), 1u);
  EXPECT_EQ(log.select("crossing", "b")[0]->time, Time::from_ms(2));
}

namespace {
// A small run with periodic and random one-shot events, several streams and ties.
std::string small_run(std::uint64_t seed) {
  Simulator sim;
  EventLog log;
  RandomStream jitter(StreamKey{.seed = seed, .subject = 0, .trial = 0, .path = "test/jitter"});
  RandomStream noise(StreamKey{.seed = seed, .subject = 0, .trial = 0, .path = "test/noise"});
  double state = 0;
  sim.schedule_every(Time::from_ms(1), Time{}, Phase::physics, [&] { state += noise.normal(); });
  sim.schedule_every(Time::from_ms(10), Time{}, Phase::record, [&] { log.record(sim.now(), "recorder", "sample", {{"state", state}}); });
  for (int i = 0; i < 50; ++i) {
    const Time at = Time::from_ns(static_cast<std::int64_t>(jitter.exponential(20.0) * 1e9));
    sim.schedule(at, Phase::control, [&, i] { log.record(sim.now(), "controller", "tick", {{"i", i}, {"p", jitter.poisson(3.0)}}); });
  }
  sim.run_until(Time::from_s(2));
  std::ostringstream out;
  log.write_jsonl(out);
  return out.str();
}
}  // namespace

TEST(EventLog, SameRunTwiceGivesIdenticalBytes) {
  const std::string a = small_run(99);
  const std::string b = small_run(99);
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, small_run(100));
}
