// Event-queue throughput (issue 2): events executed per second by the simulator, for a mix
// like a closed-loop run's (a 1 kHz physics tick, a 200 Hz EEG block tick, a 10 Hz decoder tick)
// and for a queue holding many pending one-shot events.
#include <benchmark/benchmark.h>

#include "engine/kernel/random.hpp"
#include "engine/kernel/simulator.hpp"

using namespace bcisim::kernel;

static void BM_PeriodicMix(benchmark::State& state) {
  std::int64_t events = 0;
  for (auto _ : state) {
    Simulator sim;
    std::int64_t sink = 0;
    sim.schedule_every(Time::from_ms(1), Time{}, Phase::physics, [&] { ++sink; });
    sim.schedule_every(Time::from_ms(5), Time{}, Phase::eeg, [&] { ++sink; });
    sim.schedule_every(Time::from_ms(100), Time{}, Phase::decode, [&] { ++sink; });
    sim.run_until(Time::from_s(10));
    benchmark::DoNotOptimize(sink);
    events += static_cast<std::int64_t>(sim.events_executed());
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PeriodicMix)->Unit(benchmark::kMillisecond);

static void BM_ManyPendingOneShots(benchmark::State& state) {
  const auto pending = state.range(0);
  std::int64_t events = 0;
  auto rng = RandomStream::from_seed(1);
  for (auto _ : state) {
    Simulator sim;
    std::int64_t sink = 0;
    for (std::int64_t i = 0; i < pending; ++i) {
      sim.schedule(Time::from_ns(static_cast<std::int64_t>(rng.uniform(0, 1e9))), Phase::control, [&] { ++sink; });
    }
    sim.run_until(Time::from_s(1));
    benchmark::DoNotOptimize(sink);
    events += static_cast<std::int64_t>(sim.events_executed());
  }
  state.counters["events_per_s"] = benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ManyPendingOneShots)->Arg(1'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

static void BM_NormalDraws(benchmark::State& state) {
  RandomStream r(StreamKey{.seed = 1, .path = "bench"});
  for (auto _ : state) benchmark::DoNotOptimize(r.normal());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NormalDraws);
