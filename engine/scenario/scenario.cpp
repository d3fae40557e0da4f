#include "engine/scenario/scenario.hpp"

#include <cmath>
#include <string>

#include "engine/scenario/documenter.hpp"
#include "engine/scenario/load_config.hpp"
#include "engine/scenario/number_format.hpp"
#include "engine/scenario/writer.hpp"

namespace bcisim::scenario {
namespace {

// Where a key path's value came from; for a key left to its default, the nearest enclosing
// section that the document has (at worst the document itself).
Origin origin_of(const Tree& root, std::string_view key_path) {
  const Tree* node = &root;
  Origin origin = root.origin;
  while (!key_path.empty()) {
    const auto dot = key_path.find('.');
    const std::string_view key = key_path.substr(0, dot);
    const MapEntry* entry = node->kind == Tree::Kind::kMap ? node->find(key) : nullptr;
    if (entry == nullptr) break;
    node = &entry->value;
    origin = node->origin;
    key_path = dot == std::string_view::npos ? std::string_view{} : key_path.substr(dot + 1);
  }
  return origin;
}

// Constraints between keys, which the per-field ranges cannot express.
void check_cross_fields(const Tree& tree, const Scenario& s) {
  const auto& step = s.step_response;
  if (!(step.start_time < step.duration)) {
    throw ScenarioError(origin_of(tree, "step_response.start_time"), "step_response.start_time",
                        "a time before step_response.duration (" + format_number(step.duration) + " s)",
                        format_number(step.start_time));
  }
  if (step.trace_every < s.plant.communication_step) {
    throw ScenarioError(origin_of(tree, "step_response.trace_every"), "step_response.trace_every",
                        "at least plant.communication_step (" + format_number(s.plant.communication_step) +
                            " s): the trace is sampled at communication points",
                        format_number(step.trace_every));
  }
  if (s.eeg.line_frequency != 50 && s.eeg.line_frequency != 60) {
    throw ScenarioError(origin_of(tree, "eeg.line_frequency"), "eeg.line_frequency", "50 or 60 (Hz)",
                        format_number(s.eeg.line_frequency));
  }
  const auto& cal = s.calibration;
  if (!(cal.crossing_window_start <= cal.crossing_window_end && cal.crossing_window_end < cal.crossing_slide)) {
    throw ScenarioError(origin_of(tree, "calibration.crossing_window_end"), "calibration.crossing_window_end",
                        "crossing_window_start <= crossing_window_end < crossing_slide (" +
                            format_number(cal.crossing_slide) + " s)",
                        format_number(cal.crossing_window_end));
  }
  // The closed loop (checked whatever the experiment, as the other sections are).
  if (s.task.move_max < s.task.move_min) {
    throw ScenarioError(origin_of(tree, "task.move_max"), "task.move_max",
                        "at least task.move_min (" + format_number(s.task.move_min) + " deg)", format_number(s.task.move_max));
  }
  const double h = s.plant.communication_step;
  auto multiple_of = [&](double value, std::string_view key, double base, std::string_view base_key) {
    const double ratio = value / base;
    if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6) {
      throw ScenarioError(origin_of(tree, key), std::string(key),
                          "a whole multiple of " + std::string(base_key) + " (" + format_number(base) + " s)", format_number(value));
    }
  };
  multiple_of(s.controller.control_period, "controller.control_period", h, "plant.communication_step");
  multiple_of(s.online.hop, "online.hop", h, "plant.communication_step");
  // The trace is sampled where the metrics are: at the control ticks.
  multiple_of(s.trace.every, "trace.every", s.controller.control_period, "controller.control_period");
  if (s.online.window < s.online.hop) {
    throw ScenarioError(origin_of(tree, "online.window"), "online.window",
                        "at least online.hop (" + format_number(s.online.hop) + " s)", format_number(s.online.window));
  }
  if (s.experiment == Experiment::kClosedLoop && s.calibration.ssvep_frequencies.size() != 3) {
    throw ScenarioError(origin_of(tree, "calibration.ssvep_frequencies"), "calibration.ssvep_frequencies",
                        "one LED frequency per driven link for the closed loop (3, Table II)",
                        std::to_string(s.calibration.ssvep_frequencies.size()) + " values");
  }
  if (s.online.errp_source == DecoderSource::kReference) {
    throw ScenarioError(origin_of(tree, "online.errp_source"), "online.errp_source",
                        "default, real or oracle (the ErrP decoder has no reference method)", "reference");
  }
  if (!s.arm.home_deg.empty() && s.arm.home_deg.size() != 6) {
    throw ScenarioError(origin_of(tree, "arm.home"), "arm.home", "six joint angles (or none: the URDF's home pose)",
                        std::to_string(s.arm.home_deg.size()) + " values");
  }
}

}  // namespace

Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& set_overrides) {
  Tree tree = load_document(file);
  apply_overrides(tree, set_overrides);
  Scenario scenario = read_config<Scenario>(tree);
  check_cross_fields(tree, scenario);
  return scenario;
}

std::string resolved_yaml(const Scenario& scenario) {
  return "# Resolved scenario: every key, defaults filled in (bcisim).\n" + write_config(scenario);
}

std::string schema_markdown() { return document_config<Scenario>(); }

}  // namespace bcisim::scenario
