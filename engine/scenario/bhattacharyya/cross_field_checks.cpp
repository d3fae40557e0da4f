#include "engine/scenario/bhattacharyya/cross_field_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/scenario/number_format.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario::bhattacharyya {
namespace {

[[noreturn]] void fail(const Tree& tree, const std::string& key, const std::string& expected, const std::string& got) {
  throw ScenarioError(origin_of_key(tree, key), key, expected, got);
}

// pywt.dwt_max_level: the deepest level at which the filter still fits the decimated signal.
int max_wavelet_level(std::int64_t samples, std::int64_t taps) {
  if (samples < taps - 1 || taps < 2) return 0;
  return static_cast<int>(std::floor(std::log2(static_cast<double>(samples) / static_cast<double>(taps - 1))));
}

void check_span(const Tree& tree, const std::string& key, const std::vector<double>& span, double limit_s, const std::string& limit_what,
                double window_s) {
  if (!(span[0] < span[1])) fail(tree, key, "[start, end] with start < end", format_number(span[0]) + ", " + format_number(span[1]));
  if (span[1] > limit_s + 1e-12) {
    fail(tree, key, "an end at most " + format_number(limit_s) + " s (" + limit_what + ")", format_number(span[1]));
  }
  if (span[1] - span[0] < window_s - 1e-12) {
    fail(tree, key, "a span of at least one decoder.window (" + format_number(window_s) + " s)", format_number(span[1] - span[0]) + " s");
  }
}

void check_decoder(const Tree& tree, const Scenario& s) {
  const Sections& b = s.bhattacharyya;
  const double fs_hz = static_cast<double>(s.eeg.sampling_rate);
  for (const std::string& c : b.decoder.channels) {
    if (std::find(s.eeg.channels.begin(), s.eeg.channels.end(), c) == s.eeg.channels.end()) {
      fail(tree, "decoder.channels", "channels among eeg.channels", c + " is not recorded");
    }
  }
  if (!(b.decoder.low < b.decoder.high)) {
    fail(tree, "decoder.high", "above decoder.low (" + format_number(b.decoder.low) + " Hz)", format_number(b.decoder.high));
  }
  if (!(b.decoder.high < fs_hz / 2.0)) {
    fail(tree, "decoder.high", "below the Nyquist frequency (" + format_number(fs_hz / 2.0) + " Hz at eeg.sampling_rate)",
         format_number(b.decoder.high));
  }
  const double window_samples = b.decoder.window * fs_hz;
  if (std::abs(window_samples - std::round(window_samples)) > 1e-9) {
    fail(tree, "decoder.window", "a whole number of samples at eeg.sampling_rate", format_number(window_samples) + " samples");
  }
  const int max_level = max_wavelet_level(static_cast<std::int64_t>(std::llround(window_samples)), 2 * b.decoder.wavelet_order);
  if (b.decoder.levels > max_level) {
    fail(tree, "decoder.levels",
         "at most " + std::to_string(max_level) + " (the deepest level a db" + std::to_string(b.decoder.wavelet_order) + " filter fits in " +
             format_number(std::round(window_samples)) + " samples, pywt.dwt_max_level)",
         std::to_string(b.decoder.levels));
  }
  for (double level : b.decoder.feature_levels) {
    if (level != std::floor(level) || level < 1 || level > static_cast<double>(b.decoder.levels)) {
      fail(tree, "decoder.feature_levels", "whole detail levels from 1 to decoder.levels (" + std::to_string(b.decoder.levels) + ")",
           format_number(level));
    }
  }
  check_span(tree, "offline.imagery_span", b.offline.imagery_span, b.protocol.imagery, "protocol.imagery", b.decoder.window);
  check_span(tree, "offline.rest_span", b.offline.rest_span, b.protocol.blank + b.protocol.fixation,
             "protocol.blank + protocol.fixation: before the instruction", b.decoder.window);
  const std::int64_t trials = b.protocol.sessions * b.protocol.trials_per_session;
  if (b.offline.folds > trials) {
    fail(tree, "offline.folds", "at most the number of trials (" + std::to_string(trials) + ")", std::to_string(b.offline.folds));
  }
}

}  // namespace

void check_cross_fields(const Tree& tree, const Scenario& s) {
  const Sections& b = s.bhattacharyya;
  if (b.protocol.trials_per_session % 6 != 0) {
    fail(tree, "protocol.trials_per_session", "a multiple of 6 (each of the six movements equally often)",
         std::to_string(b.protocol.trials_per_session));
  }
  // The decoder and its offline evaluation: the experiments that record EEG (the planner alone
  // records none and keeps the EEG defaults).
  if (s.experiment != Experiment::kBhattacharyyaPlanner) check_decoder(tree, s);
  const PlannerConfig& p = b.planner;
  if (p.via_phi.size() != p.via_theta.size()) {
    fail(tree, "planner.via_phi", "as many values as planner.via_theta (" + std::to_string(p.via_theta.size()) + ")",
         std::to_string(p.via_phi.size()) + " values");
  }
  if (p.iwo.max_population < p.iwo.initial_population) {
    fail(tree, "planner.iwo.max_population", "at least planner.iwo.initial_population (" + std::to_string(p.iwo.initial_population) + ")",
         std::to_string(p.iwo.max_population));
  }
  if (p.iwo.min_seeds > p.iwo.max_seeds) {
    fail(tree, "planner.iwo.min_seeds", "at most planner.iwo.max_seeds (" + std::to_string(p.iwo.max_seeds) + ")", std::to_string(p.iwo.min_seeds));
  }
  if (p.iwo.final_sd > p.iwo.initial_sd) {
    fail(tree, "planner.iwo.final_sd", "at most planner.iwo.initial_sd (" + format_number(p.iwo.initial_sd) + ")", format_number(p.iwo.final_sd));
  }
  if (!(p.limits.lower < p.limits.upper)) {
    fail(tree, "planner.limits.upper", "above planner.limits.lower (" + format_number(p.limits.lower) + " deg)", format_number(p.limits.upper));
  }
  const OnlineConfig& o = b.online;
  // With the limits enforced, a pose the arm must reach has to lie inside them.
  if (p.limits.enforce) {
    auto inside = [&](const std::string& key, const std::vector<double>& angles) {
      for (double a : angles) {
        if (a < p.limits.lower || a > p.limits.upper) {
          fail(tree, key,
               "angles inside planner.limits [" + format_number(p.limits.lower) + ", " + format_number(p.limits.upper) +
                   "] deg, or planner.limits.enforce: false",
               format_number(a));
        }
      }
    };
    if (s.experiment == Experiment::kBhattacharyyaPlanner) {
      inside("planner.via_theta", p.via_theta);
      inside("planner.via_phi", p.via_phi);
    }
    if (s.experiment == Experiment::kBhattacharyyaOnline) {
      inside("online.target_theta", o.target_theta);
      inside("online.target_phi", o.target_phi);
      inside("online.start", o.start);
    }
  }
  if (o.target_phi.size() != o.target_theta.size()) {
    fail(tree, "online.target_phi", "as many values as online.target_theta (" + std::to_string(o.target_theta.size()) + ")",
         std::to_string(o.target_phi.size()) + " values");
  }
  // The ODE arm is built from robots/bhattacharyya_2dof.urdf: the energy comparison is only
  // meaningful when the planner's model is that arm.
  const bool planner_arm = p.ode_arm && s.experiment == Experiment::kBhattacharyyaPlanner;
  const bool online_arm = o.ode_arm && s.experiment == Experiment::kBhattacharyyaOnline;
  if (planner_arm || online_arm) {
    const std::string off = planner_arm ? "planner.ode_arm: false" : "online.ode_arm: false";
    const ArmModelConfig urdf{};
    auto same = [&](const char* key, double value, double urdf_value) {
      if (value != urdf_value) {
        fail(tree, std::string("planner.arm.") + key, format_number(urdf_value) + " (the ODE arm's, robots/bhattacharyya_2dof.urdf), or " + off,
             format_number(value));
      }
    };
    same("upper_length", p.arm.upper_length, urdf.upper_length);
    same("upper_mass", p.arm.upper_mass, urdf.upper_mass);
    same("fore_length", p.arm.fore_length, urdf.fore_length);
    same("fore_mass", p.arm.fore_mass, urdf.fore_mass);
    if (p.arm.z_axis != ZAxis::kUp) fail(tree, "planner.arm.z_axis", "up (the ODE arm's +z), or " + off, "down");
  }
  // The ODE arm starts strictly inside its joints' limits (models/arm/bhattacharyya_2dof.hpp).
  if (online_arm) {
    for (double a : o.start) {
      if (!(a > 0.0 && a < 120.0)) {
        fail(tree, "online.start", "angles strictly inside (0, 120) deg, the ODE arm's joint limits, or online.ode_arm: false", format_number(a));
      }
    }
  }
}

}  // namespace bcisim::scenario::bhattacharyya
