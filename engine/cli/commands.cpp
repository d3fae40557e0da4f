#include "engine/cli/commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <complex>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>

#include "eeg_synth/subject_profile.hpp"
#include "engine/cli/experiments.hpp"
#include "engine/cli/interrupts.hpp"
#include "engine/cli/terminal_progress.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/rakshit2020/linear_analysis.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/document_loader.hpp"
#include "engine/scenario/scenario.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/run/text_format.hpp"
#include "models/plant/root_locus_csv.hpp"

namespace bcisim::cli {
namespace {

using run::format_double;

std::string complex_text(std::complex<double> z) {
  if (std::fabs(z.imag()) < 1e-12 * std::max(1.0, std::fabs(z.real()))) return format_double("%.6g", z.real());
  return format_double("%.6g", z.real()) + (z.imag() < 0 ? " - " : " + ") + format_double("%.6g", std::fabs(z.imag())) + "j";
}

// Polynomial in descending powers of s, e.g. "1.24e-05 s^3 + 0.000746 s^2 + 0.00372 s".
std::string polynomial_text(const plant::Polynomial& p) {
  std::string out;
  for (int i = static_cast<int>(p.size()) - 1; i >= 0; --i) {
    const double c = p[i];
    if (c == 0.0) continue;
    if (!out.empty()) out += c < 0 ? " - " : " + ";
    else if (c < 0) out += "-";
    out += format_double("%.6g", std::fabs(c));
    if (i >= 1) out += " s";
    if (i >= 2) {
      out += '^';
      out += std::to_string(i);
    }
  }
  return out.empty() ? "0" : out;
}

std::string experiment_name(scenario::Experiment e) {
  for (const auto& choice : scenario::kExperimentChoices)
    if (choice.value == e) return std::string(choice.name);
  return "?";
}

scenario::rakshit2020::Coefficients parse_coefficients(const std::string& s) {
  return s == "rounded_eq20" ? scenario::rakshit2020::Coefficients::kRoundedEq20 : scenario::rakshit2020::Coefficients::kExact;
}

}  // namespace

bool accept_output_target(const std::filesystem::path& dir, const run::OutputTargetCheck& check, bool force, const char* earlier_note) {
  switch (check.kind) {
    case run::OutputTarget::kAbsent:
    case run::OutputTarget::kEmptyDirectory:
      return true;
    case run::OutputTarget::kEarlierRun:
      std::cerr << "bcisim: " << dir.string() << ": " << earlier_note << "\n";
      return true;
    case run::OutputTarget::kOther:
      if (force) {
        std::cerr << "bcisim: --force: " << dir.string() << " " << check.reason << "; it will be replaced\n";
        return true;
      }
      std::cerr << "bcisim: --out " << dir.string() << ": " << check.reason
                << "; refusing to replace it (choose another --out, or add --force to replace it)\n";
      return false;
  }
  return false;
}

int run_command(const RunArgs& args) {
  run::set_worker_threads(args.jobs > 0 ? static_cast<std::size_t>(args.jobs) : std::max(1u, std::thread::hardware_concurrency()));
  scenario::Scenario sc;
  try {
    sc = scenario::load_scenario(args.scenario_file, args.set_overrides);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  const std::filesystem::path out_dir = args.out_dir ? *args.out_dir : std::filesystem::path("results") / sc.name;
  try {
    const auto& accepted = args.accepted_experiments;
    if (!accepted.empty() && std::find(accepted.begin(), accepted.end(), sc.experiment) == accepted.end()) {
      // Located at the file's `experiment:` line (after `extends`), naming what was found.
      const scenario::Tree tree = scenario::load_document(args.scenario_file);
      const scenario::MapEntry* entry = tree.find("experiment");
      const scenario::Origin where = entry != nullptr ? entry->value.origin : scenario::Origin{args.scenario_file.string(), 0, 0};
      std::string expected;
      for (const scenario::Experiment e : accepted) expected += (expected.empty() ? "" : " or ") + std::string(experiment_name(e));
      std::cerr << scenario::to_string(where) << ": experiment: expected " << expected << " for bcisim "
                << args.command << ", got " << experiment_name(sc.experiment) << " (bcisim run runs any experiment)\n";
      return kExitBadInput;
    }
    if (!sc.sweep.grid.empty()) {
      std::cerr << "bcisim: note: " << args.scenario_file.string() << " has a sweep.grid (" << sc.sweep.grid.front()
                << (sc.sweep.grid.size() > 1 ? ", ..." : "") << "); bcisim " << args.command
                << " makes the one run of the file's own values; bcisim sweep " << args.scenario_file.string()
                << " --out DIR runs the grid\n";
    }
    if (!accept_output_target(out_dir, run::inspect_output_target(out_dir), args.force, "replacing the earlier run there")) return kExitBadInput;
    // An interrupted run removes its staging directory: nothing incomplete is left, and an
    // earlier run in out_dir stays as it was.
    const std::filesystem::path staging = run::staging_dir_of(out_dir);
    const bool had_earlier = std::filesystem::exists(out_dir);
    const InterruptWatcher watcher([&staging, &out_dir, had_earlier](int signo) {
      std::error_code ec;
      std::filesystem::remove_all(staging, ec);
      std::cerr << "\nbcisim: interrupted by " << signal_name(signo) << ": the run stopped and its partial output "
                << staging.string() << " was removed; "
                << (had_earlier ? out_dir.string() + " holds what it held before" : "nothing was written to " + out_dir.string()) << "\n";
      std::filesystem::remove_all(staging, ec);  // in case the run made a folder meanwhile
      std::_Exit(InterruptWatcher::exit_code(signo));
    });
    const run::ExperimentOutput output = run::run_to_directory(all_experiments(), sc, out_dir, terminal_progress(),
                                                               run::locate_keys_in(args.scenario_file, args.set_overrides));
    std::cout << output.summary << "results in " << out_dir.string() << "\n";
  } catch (const scenario::ScenarioError& e) {
    // Bad input found only when the experiment builds its parts (a URDF that does not load).
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "bcisim: run failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
  return kExitOk;
}

int validate_command(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  try {
    const scenario::Scenario sc = scenario::load_scenario(file, sets);
    std::cout << file.string() << ": ok (scenario '" << sc.name << "')\n";
    return kExitOk;
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
}

int subjects_command(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  scenario::Scenario sc;
  try {
    sc = scenario::load_scenario(file, sets);
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<std::vector<eeg::ProfileRow>> profiles;
  for (std::int64_t i = 0; i < sc.subjects.count; ++i) {
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + i);
    profiles.push_back(eeg::describe(eeg::draw_subject(run::to_population_params(sc.subjects), sc.subjects.population_seed, index)));
  }
  std::cout << "subjects " << sc.subjects.first << ".." << sc.subjects.first + sc.subjects.count - 1 << " of population seed "
            << sc.subjects.population_seed << "\n";
  std::printf("%-26s %-6s", "parameter", "unit");
  for (std::int64_t i = 0; i < sc.subjects.count; ++i) std::printf("  s%-7lld", static_cast<long long>(sc.subjects.first + i));
  std::printf("\n");
  for (std::size_t r = 0; r < profiles.front().size(); ++r) {
    std::printf("%-26s %-6s", profiles.front()[r].name.c_str(), profiles.front()[r].unit.c_str());
    for (const auto& p : profiles) {
      // Integers as integers (population_seed 20200303, not 2.02e+07).
      const double v = p[r].value;
      if (v == std::floor(v) && std::fabs(v) < 1e15) std::printf(" %9lld", static_cast<long long>(v));
      else std::printf(" %9.4g", v);
    }
    std::printf("\n");
  }
  std::fflush(stdout);
  return kExitOk;
}

int schema_command() {
  std::cout << scenario::schema_markdown();
  return kExitOk;
}

int analyze_root_locus_command(const RootLocusArgs& a) {
  run::LinearAnalysisInput in;
  in.lambda_per_s = a.lambda_per_s;
  in.delta_t_s = a.delta_t_s;
  in.coefficients = parse_coefficients(a.coefficients);
  const plant::TransferFunction ol = run::paper_open_loop(in);
  const plant::StabilityMargin margin = plant::stability_margin_gain(ol, in.margin_search_k_max);

  std::cout << "open loop G1(s)G2(s) = K (" << polynomial_text(ol.numerator()) << ") / (" << polynomial_text(ol.denominator())
            << ")\n";
  std::cout << "  lambda " << format_double("%g", a.lambda_per_s) << " 1/s, dT " << format_double("%g", a.delta_t_s) << " s, "
            << (in.coefficients == scenario::rakshit2020::Coefficients::kExact ? "Table I coefficients" : "eq. (20) coefficients as printed")
            << "\n";
  std::cout << "  open-loop poles:";
  for (const auto& p : ol.poles()) std::cout << "  " << complex_text(p);
  std::cout << "\n  open-loop zeros:";
  for (const auto& z : ol.zeros()) std::cout << "  " << complex_text(z);
  std::cout << "\n";
  if (!margin.ok) {
    std::cerr << "bcisim: stability margin not found: " << margin.error << "\n";
    return kExitRunFailed;
  }
  std::cout << "stability margin: 0 < K < " << format_double("%.4f", margin.gain) << "   (paper, Section IV: 4.12)\n";
  std::cout << "  imaginary-axis crossing at +-" << format_double("%.4f", margin.crossing_frequency_rad_s) << " rad/s; Routh-Hurwitz: "
            << (margin.routh_stable_below ? "stable" : "UNSTABLE") << " at K*(1-1e-6), "
            << (margin.routh_stable_above ? "STABLE" : "unstable") << " at K*(1+1e-6)\n";
  if (a.csv_path) {
    const auto locus = plant::root_locus(ol, plant::linear_gains(0.0, a.k_max, a.points));
    if (const auto err = plant::write_root_locus_files(*a.csv_path, ol, locus, margin, plant::LoopDescription{a.lambda_per_s, a.delta_t_s, a.coefficients})) {
      std::cerr << "bcisim: " << *err << "\n";
      return kExitRunFailed;
    }
    std::cout << "root locus: " << *a.csv_path << " (" << a.points << " gains in [0, " << format_double("%g", a.k_max) << "]), "
              << plant::root_locus_features_path(*a.csv_path) << "\n";
  }
  return kExitOk;
}

int analyze_step_command(const StepArgs& a) {
  run::LinearAnalysisInput in;
  in.lambda_per_s = a.lambda_per_s;
  in.delta_t_s = a.delta_t_s;
  in.coefficients = parse_coefficients(a.coefficients);
  in.gain = a.gain;
  in.step_duration_s = a.duration_s;
  in.step_dt_s = a.dt_s;
  const run::LinearAnalysisResult r = run::analyze_linear_loop(in);
  std::cout << "linear closed loop K G1 G2 / (1 + K G1 G2), K " << format_double("%g", a.gain) << ", lambda " << format_double("%g", a.lambda_per_s)
            << " 1/s, dT " << format_double("%g", a.delta_t_s) << " s, unit step over " << format_double("%g", a.duration_s) << " s\n";
  if (!r.step.stable) {
    std::cout << "  closed loop UNSTABLE (margin 0 < K < " << (r.margin.ok ? format_double("%.4f", r.margin.gain) : std::string("?")) << ")\n";
    return kExitOk;
  }
  std::cout << "  peak overshoot     " << format_double("%.3f", r.step.peak_overshoot_pct) << " %  (peak " << format_double("%.5f", r.step.peak_value)
            << " at " << format_double("%.4f", r.step.peak_time_s) << " s)\n";
  std::cout << "  rise time 10-90 %  " << format_double("%.4f", r.step.rise_time_10_90_s) << " s\n";
  std::cout << "  2 % settling time  " << (r.step.settled ? format_double("%.4f", r.step.settling_time_2pct_s) + " s" : std::string("not settled"))
            << "\n";
  std::cout << "  steady-state error " << format_double("%.3e", r.step.steady_state_error_pct) << " % (at t = " << format_double("%g", a.duration_s)
            << " s)\n";
  return kExitOk;
}

}  // namespace bcisim::cli
