#pragma once
// Metrics of a sampled signal (a trace recorded by the run), shared by the experiments.
// Definitions are fixed here, in one place, and tested (tests/run/sampled_metrics_test.cpp).
#include <optional>
#include <span>

namespace bcisim::run {

// First time at or after index `from` at which y reaches `level` (crossing in either direction),
// located by linear interpolation between samples. nullopt if it never does.
std::optional<double> first_crossing_time(std::span<const double> t, std::span<const double> y, double level,
                                          std::size_t from = 0);

// Settling time: the time after which y stays within target ± band until the end of the trace,
// measured from t_start. The exit from the band is located by linear interpolation. Returns 0 if
// y is inside the band from t_start on, nullopt if the last sample is outside the band (never settles).
std::optional<double> settling_time(std::span<const double> t, std::span<const double> y, double target, double band,
                                    double t_start);

}  // namespace bcisim::run
