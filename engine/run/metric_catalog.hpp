#pragma once
// The object paths of each experiment's metrics.json (arrays left out: a sweep's columns never
// come from them), so that a `bcisim sweep --metrics PREFIX` or a scenario's sweep.metrics can be
// checked before anything runs. tests/run/metric_catalog_test.cpp keeps this list equal to
// what the experiments write (the committed regression baselines of every experiment).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// The paths (dotted; '*' stands for any one key, e.g. decoder_sources.*) of the experiment's
// metrics.json leaves and objects outside arrays.
const std::vector<std::string_view>& metric_paths(scenario::Experiment experiment);

struct MetricPrefixProblem {
  std::size_t segment_start = 0;  // 0-based offset of the first unknown segment in the prefix
  std::string message;            // "no metric 'contrl' (did you mean 'control'?)"
};
// Whether a dotted prefix names a metric or an object of metrics of this experiment.
std::optional<MetricPrefixProblem> check_metric_prefix(scenario::Experiment experiment, std::string_view prefix);

}  // namespace bcisim::run
