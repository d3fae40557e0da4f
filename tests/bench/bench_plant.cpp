// Cost of one 1 ms communication step of the CVODE DC motor (eq. 18, Table I).
// Link: bcisim_plant + benchmark::benchmark_main.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "models/plant/dc_motor.hpp"

namespace {

using bcisim::plant::DcMotor;

// Constant 1 V: CVODE keeps its BDF history across steps (no CVodeReInit).
void BM_DcMotorStep1msConstantVoltage(benchmark::State& state) {
  DcMotor motor;
  std::int64_t k = 0;
  for (auto _ : state) {
    ++k;
    const auto r = motor.advance_to(static_cast<double>(k * 1'000'000) * 1e-9, 1.0);
    if (!r.ok) {
      state.SkipWithError(r.reason.c_str());
      break;
    }
  }
  state.counters["cvode_steps_per_call"] = benchmark::Counter(
      static_cast<double>(motor.stats().steps) / static_cast<double>(k > 0 ? k : 1));
}
BENCHMARK(BM_DcMotorStep1msConstantVoltage);

// Voltage flips sign every 10 ms (a CVodeReInit every 10th step), as a bang-bang BCI command.
void BM_DcMotorStep1msSwitchingVoltage(benchmark::State& state) {
  DcMotor motor;
  std::int64_t k = 0;
  for (auto _ : state) {
    ++k;
    const double v = (k / 10) % 2 == 0 ? 1.0 : -1.0;
    const auto r = motor.advance_to(static_cast<double>(k * 1'000'000) * 1e-9, v);
    if (!r.ok) {
      state.SkipWithError(r.reason.c_str());
      break;
    }
  }
  state.counters["cvode_steps_per_call"] = benchmark::Counter(
      static_cast<double>(motor.stats().steps) / static_cast<double>(k > 0 ? k : 1));
}
BENCHMARK(BM_DcMotorStep1msSwitchingVoltage);

}  // namespace
