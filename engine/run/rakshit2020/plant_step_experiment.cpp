#include "engine/run/rakshit2020/plant_step_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "engine/kernel/simulator.hpp"
#include "engine/run/rakshit2020/linear_analysis.hpp"
#include "engine/run/rakshit2020/sampled_metrics.hpp"
#include "engine/run/scenario_mapping.hpp"
#include "engine/run/text_format.hpp"
#include "models/plant/dc_motor.hpp"
#include "models/plant/root_locus_csv.hpp"

namespace bcisim::run {
namespace {

using kernel::Phase;
using kernel::Time;
using nlohmann::ordered_json;

// The motor trace, sampled by the recorder at every communication point.
struct MotorTrace {
  std::vector<double> t_s, voltage_v, current_a, speed_rad_s, angle_rad;
  void push(double t, double v, const plant::DcMotorState& s) {
    t_s.push_back(t);
    voltage_v.push_back(v);
    current_a.push_back(s.current_a);
    speed_rad_s.push_back(s.speed_rad_s);
    angle_rad.push_back(s.angle_rad);
  }
};

// JSON value for an optional metric: the number, or null when it does not exist (never NaN).
ordered_json optional_number(const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); }

}  // namespace

ExperimentOutput run_plant_step(const scenario::Scenario& sc) {
  ExperimentOutput out;
  const auto& cfg = sc.step_response;
  const plant::DcMotorParams params = to_motor_params(sc.plant.motor);

  // ---- Simulation: the kernel drives the motor in communication steps -----------------------
  kernel::Simulator sim;
  kernel::EventLog& log = out.events;
  plant::DcMotor motor(params, to_solver_options(sc.plant.solver));
  const Time h = Time::from_seconds_rounded(sc.plant.communication_step);
  const Time t_step = Time::from_seconds_rounded(cfg.start_time);
  const Time t_end = Time::from_seconds_rounded(cfg.duration);
  double held_voltage_v = 0.0;
  std::string failure;
  MotorTrace trace;

  log.record(Time{}, "run", "start", {{"experiment", "plant_step"}, {"communication_step_s", h.seconds()}});
  if (t_step <= t_end) {
    sim.schedule(t_step, Phase::control, [&] {
      held_voltage_v = cfg.voltage;
      log.record(sim.now(), "stimulus", "voltage_step", {{"voltage_v", cfg.voltage}});
    });
  }
  // The step contract of engine/kernel/phase.hpp: physics at t integrates [t - h, t] with the
  // voltage held since t - h; the voltage step set in the control phase is held from then on.
  sim.schedule_every(h, h, Phase::physics, [&] {
    const plant::StepResult r = motor.advance_to(sim.now().seconds(), held_voltage_v);
    if (!r) {
      failure = r.reason;
      log.record(sim.now(), "motor", "solver_failure", {{"reason", r.reason}});
      sim.stop();
    }
  });
  sim.schedule_every(h, Time{}, Phase::record, [&] { trace.push(sim.now().seconds(), held_voltage_v, motor.state()); });
  sim.run_until(t_end);
  log.record(sim.now(), "run", "end", {{"failed", !failure.empty()}});

  // ---- Metrics, from the trace -----------------------------------------------------------
  const double expected_speed_per_volt =
      params.torque_constant /
      (params.torque_constant * params.back_emf_constant + params.armature_resistance * params.viscous_friction);
  const plant::DcMotorState final_state = motor.state();
  const double t_step_s = t_step.seconds();
  std::size_t step_index = 0;
  while (step_index < trace.t_s.size() && trace.t_s[step_index] < t_step_s) ++step_index;
  const bool stepped = failure.empty() && t_step <= t_end && cfg.voltage != 0.0;

  ordered_json motor_json;
  motor_json["voltage_v"] = cfg.voltage;
  motor_json["step_time_s"] = t_step_s;
  motor_json["final_time_s"] = motor.time_s();
  motor_json["final_current_a"] = final_state.current_a;
  motor_json["final_speed_rad_s"] = final_state.speed_rad_s;
  motor_json["final_angle_rad"] = final_state.angle_rad;
  motor_json["steady_state_speed_rad_s_per_v"] = stepped ? ordered_json(final_state.speed_rad_s / cfg.voltage) : ordered_json(nullptr);
  motor_json["expected_steady_state_speed_rad_s_per_v"] = expected_speed_per_volt;
  std::optional<double> time_constant, settling;
  if (stepped) {
    const double final_speed = final_state.speed_rad_s;
    if (const auto t63 = first_crossing_time(trace.t_s, trace.speed_rad_s, (1.0 - std::exp(-1.0)) * final_speed, step_index)) {
      time_constant = *t63 - t_step_s;
    }
    settling = settling_time(trace.t_s, trace.speed_rad_s, final_speed, 0.02 * std::fabs(final_speed), t_step_s);
  }
  motor_json["speed_time_constant_s"] = optional_number(time_constant);
  motor_json["speed_settling_time_2pct_s"] = optional_number(settling);
  double peak_current = 0.0;
  for (double i : trace.current_a) peak_current = std::max(peak_current, std::fabs(i));
  motor_json["peak_current_a"] = peak_current;

  const plant::EnergyLedger e = motor.energy();
  ordered_json energy;
  energy["electrical_input_j"] = e.electrical_input_j;
  energy["kinetic_stored_j"] = e.kinetic_stored_j;
  energy["magnetic_stored_j"] = e.magnetic_stored_j;
  energy["resistive_loss_j"] = e.resistive_loss_j;
  energy["viscous_loss_j"] = e.viscous_loss_j;
  energy["balance_residual_j"] = e.balance_residual_j();
  energy["balance_relative_error"] =
      e.electrical_input_j != 0.0 ? ordered_json(std::fabs(e.balance_residual_j()) / std::fabs(e.electrical_input_j)) : ordered_json(nullptr);
  motor_json["energy"] = energy;
  const plant::DcMotorSolverStats st = motor.stats();
  motor_json["solver"] = {{"steps", st.steps},
                          {"rhs_evaluations", st.rhs_evaluations},
                          {"jacobian_evaluations", st.jacobian_evaluations},
                          {"error_test_failures", st.error_test_failures},
                          {"reinitializations", st.reinitializations}};

  // ---- Linear analysis (Section IV) --------------------------------------------------------
  LinearAnalysisInput lin = to_linear_analysis_input(sc);
  const LinearAnalysisResult la = analyze_linear_loop(lin);
  ordered_json analysis;
  analysis["lambda_per_s"] = lin.lambda_per_s;
  analysis["delta_t_s"] = lin.delta_t_s;
  analysis["coefficients"] = lin.coefficients == scenario::Coefficients::kExact ? "exact" : "rounded_eq20";
  if (la.margin.ok) {
    analysis["stability_margin_gain"] = la.margin.gain;
    analysis["crossing_frequency_rad_s"] = la.margin.crossing_frequency_rad_s;
    analysis["routh_stable_below_margin"] = la.margin.routh_stable_below;
    analysis["routh_stable_above_margin"] = la.margin.routh_stable_above;
  } else {
    analysis["stability_margin_gain"] = nullptr;
    analysis["stability_margin_error"] = la.margin.error;
  }
  ordered_json step;
  step["gain"] = lin.gain;
  step["stable"] = la.step.stable;
  if (la.step.stable) {
    step["peak_overshoot_pct"] = la.step.peak_overshoot_pct;
    step["peak_time_s"] = la.step.peak_time_s;
    step["rise_time_10_90_s"] = la.step.rise_time_10_90_s;
    step["settling_time_2pct_s"] = la.step.settled ? ordered_json(la.step.settling_time_2pct_s) : ordered_json(nullptr);
    step["steady_state_error_pct"] = la.step.steady_state_error_pct;
  }
  analysis["linear_step"] = step;
  // The locus of Fig. 4 over [0, k_max], for scripts/plot.py root-locus.
  {
    const auto locus = plant::root_locus(la.open_loop_without_gain,
                                         plant::linear_gains(0.0, sc.analysis.root_locus.k_max, static_cast<int>(sc.analysis.root_locus.points)));
    std::ostringstream csv, features;
    plant::write_root_locus_csv(csv, locus);
    plant::write_root_locus_features_json(features, la.open_loop_without_gain, la.margin,
                                          plant::LoopDescription{sc.analysis.lambda, sc.analysis.delta_t,
                                                                 sc.analysis.coefficients == scenario::Coefficients::kExact ? "exact" : "rounded_eq20"});
    out.extra_files.emplace_back("root_locus.csv", csv.str());
    out.extra_files.emplace_back("root_locus.features.json", features.str());
  }

  // ---- Trials ------------------------------------------------------------------------------
  ordered_json trials;
  trials["total"] = 1;
  trials["failed"] = failure.empty() ? 0 : 1;
  trials["failures"] = ordered_json::array();
  if (!failure.empty()) trials["failures"].push_back({{"trial", 0}, {"reason", failure}});
  out.trials_csv = "trial,status,reason\n";
  out.trials_csv += failure.empty() ? "0,ok,\n" : "0,failed,\"" + failure + "\"\n";

  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "plant_step";
  out.metrics["seed"] = sc.seed;
  out.metrics["motor"] = motor_json;
  out.metrics["analysis"] = analysis;
  out.metrics["trials"] = trials;

  // ---- Optional trace, decimated from the communication-step trace --------------------------
  if (cfg.trace) {
    const auto stride = std::max<std::int64_t>(1, Time::from_seconds_rounded(cfg.trace_every).ns() / h.ns());
    std::string csv = "t_s,voltage_v,current_a,speed_rad_s,angle_rad\n";
    char row[160];
    for (std::size_t k = 0; k < trace.t_s.size(); k += static_cast<std::size_t>(stride)) {
      std::snprintf(row, sizeof row, "%.9g,%.17g,%.17g,%.17g,%.17g\n", trace.t_s[k], trace.voltage_v[k], trace.current_a[k],
                    trace.speed_rad_s[k], trace.angle_rad[k]);
      csv += row;
    }
    out.trace_csv = std::move(csv);
  }

  // ---- Summary -----------------------------------------------------------------------------
  std::string& s = out.summary;
  s += sc.name + " (plant_step), seed " + std::to_string(sc.seed) + "\n";
  s += "DC motor, eq. (18) / Table I, " + format_double("%g", cfg.voltage) + " V step at " + format_double("%g", t_step_s) +
       " s, CVODE in " + format_double("%g", h.seconds() * 1e3) + " ms communication steps\n";
  if (!failure.empty()) {
    s += "  FAILED trial: " + failure + "\n";
  } else if (stepped) {
    s += "  steady-state speed     " + format_double("%.4f", final_state.speed_rad_s / cfg.voltage) + " rad/s per V (K_T/(K_T K_E + R_a B_m) = " +
         format_double("%.4f", expected_speed_per_volt) + ")\n";
    s += "  speed time constant    " + (time_constant ? format_double("%.4f", *time_constant) + " s" : std::string("n/a")) + "\n";
    s += "  speed 2 % settling     " + (settling ? format_double("%.4f", *settling) + " s" : std::string("not settled")) + "\n";
    s += "  peak current           " + format_double("%.4f", peak_current) + " A\n";
    s += "  energy balance error   " + format_double("%.2e", std::fabs(e.balance_residual_j()) / std::max(1e-300, std::fabs(e.electrical_input_j))) +
         " (relative)\n";
  }
  s += "Linear loop G1(s)G2(s), eq. (17)-(19): lambda " + format_double("%g", lin.lambda_per_s) + " 1/s, dT " + format_double("%g", lin.delta_t_s) +
       " s, " + std::string(lin.coefficients == scenario::Coefficients::kExact ? "Table I coefficients" : "eq. (20) coefficients") + "\n";
  if (la.margin.ok) {
    s += "  stability margin       0 < K < " + format_double("%.4f", la.margin.gain) + " (paper: 4.12); Routh-Hurwitz: " +
         (la.margin.routh_stable_below ? "stable" : "UNSTABLE") + " below, " + (la.margin.routh_stable_above ? "STABLE" : "unstable") +
         " above\n";
  } else {
    s += "  stability margin       not found: " + la.margin.error + "\n";
  }
  if (la.step.stable) {
    s += "  linear step at K = " + format_double("%g", lin.gain) + "  overshoot " + format_double("%.2f", la.step.peak_overshoot_pct) + " %, 2 % settling " +
         (la.step.settled ? format_double("%.3f", la.step.settling_time_2pct_s) + " s" : std::string("not settled")) + ", steady-state error " +
         format_double("%.2e", la.step.steady_state_error_pct) + " %\n";
  } else {
    s += "  linear step at K = " + format_double("%g", lin.gain) + "  closed loop unstable\n";
  }
  return out;
}

}  // namespace bcisim::run
