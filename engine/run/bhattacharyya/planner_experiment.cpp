#include "engine/run/bhattacharyya/planner_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
#include <utility>

#include "engine/kernel/random.hpp"
#include "engine/run/bhattacharyya/arm_motion.hpp"
#include "engine/run/bhattacharyya/planner_options.hpp"
#include "engine/run/text_format.hpp"
#include "models/arm/bhattacharyya_2dof.hpp"

namespace bcisim::run::bhattacharyya {
namespace {

using nlohmann::ordered_json;
namespace ctl = control::bhattacharyya;

// Table 4 of the paper.
struct PaperOptimizer {
  const char* name;
  double energy;
  double evaluations;
};
constexpr PaperOptimizer kPaperTable4[] = {{"de", 1.039e4, 260}, {"pso", 1.353e4, 390}, {"iwo", 1.228e4, 310}};

const PaperOptimizer* paper_row(const std::string& name) {
  for (const PaperOptimizer& p : kPaperTable4) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

struct Moments {
  double mean = 0, sd = 0, min = 0, max = 0;
};
Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  m.min = m.max = v[0];
  for (double x : v) {
    m.mean += x;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return m;
}
ordered_json to_json(const Moments& m) { return ordered_json{{"mean", m.mean}, {"sd", m.sd}, {"min", m.min}, {"max", m.max}}; }

// The ODE arm along `plan`: the model's energy terms on the reference, the ODE bodies' energy and
// the motors' books, sampled every 1 ms control tick (rectangle rule, as the ticks are the
// co-simulation's communication steps).
ordered_json follow_on_ode_arm(const scenario::Scenario& sc, const ctl::PlannedTrajectory& plan, std::string& summary) {
  const auto& p = sc.bhattacharyya.planner;
  const ctl::TwoLinkArmGeometry geometry = to_arm_geometry(p.arm);
  const ctl::EnergyModel model = to_energy_model(p.energy_model);
  arm::bhattacharyya_2dof::Options o;
  o.start_theta_rad = plan.segments.front().boundary.start.theta_rad;
  o.start_phi_rad = plan.segments.front().boundary.start.phi_rad;
  std::string error;
  auto motion = TwoLinkArmMotion::create(arm::bhattacharyya_2dof::arm_options(o), control::ServoDesign{}, &error);
  if (!motion) return ordered_json{{"status", "failed"}, {"reason", error}};
  constexpr double kTickS = 1e-3;
  const auto ticks = static_cast<std::int64_t>(std::llround(plan.duration_s() / kTickS));
  const arm::ArmEnergyAccount start = motion->arm().energy();
  // The ODE arm's potential energy is m g z with z = 0 at its shoulder; the model's zero is the
  // ground, base_height below: shift by (m1 + m2) g H to compare like with like.
  const double ground_shift_j = (geometry.upper_mass_kg + geometry.fore_mass_kg) * geometry.gravity_m_s2 * geometry.base_height_m;
  double model_kinetic_j_s = 0, model_potential_j_s = 0, ode_kinetic_j_s = 0, ode_potential_j_s = 0;
  ctl::EnergyTerms model_start{}, model_end{};
  std::int64_t tick = 0;
  const TrackReport report = motion->follow(
      [&](double t_s, control::JointReference& out) {
        const ctl::ArmMotion m = plan.motion_at(std::min(t_s, plan.duration_s()));
        out.position_rad = {m.theta.angle_rad, m.phi.angle_rad};
        out.velocity_rad_s = {m.theta.velocity_rad_s, m.phi.velocity_rad_s};
        out.acceleration_rad_s2 = {m.theta.acceleration_rad_s2, m.phi.acceleration_rad_s2};
      },
      ticks,
      [&] {
        ++tick;
        const double t_s = static_cast<double>(tick) * kTickS;
        const ctl::ArmMotion m = plan.motion_at(std::min(t_s, plan.duration_s()));
        const ctl::EnergyTerms e =
            ctl::mechanical_energy_terms(geometry, model, m.theta.angle_rad, m.phi.angle_rad, m.theta.velocity_rad_s, m.phi.velocity_rad_s);
        if (tick == 1) model_start = e;
        model_end = e;
        model_kinetic_j_s += e.kinetic_J * kTickS;
        model_potential_j_s += e.potential_J * kTickS;
        const arm::ArmEnergyAccount a = motion->arm().energy();
        ode_kinetic_j_s += a.arm_kinetic_j * kTickS;
        ode_potential_j_s += (a.arm_potential_j + ground_shift_j) * kTickS;
      });
  if (!report.ok()) return ordered_json{{"status", "failed"}, {"reason", report.failure}};
  const arm::ArmEnergyAccount end = motion->arm().energy();
  ordered_json j;
  j["status"] = "ok";
  j["duration_s"] = plan.duration_s();
  j["max_tracking_error_deg"] = {report.max_abs_error_rad[0] * 180.0 / ctl::kPi, report.max_abs_error_rad[1] * 180.0 / ctl::kPi};
  j["saturated_ticks"] = report.saturated_ticks;
  j["planner_objective_j_s"] = plan.total_energy_integral_J_s;
  j["model_integral_j_s"] = model_kinetic_j_s + model_potential_j_s;
  j["ode_integral_j_s"] = ode_kinetic_j_s + ode_potential_j_s;
  j["model_kinetic_integral_j_s"] = model_kinetic_j_s;
  j["ode_kinetic_integral_j_s"] = ode_kinetic_j_s;
  j["model_potential_integral_j_s"] = model_potential_j_s;
  j["ode_potential_integral_j_s"] = ode_potential_j_s;
  j["model_mechanical_change_j"] = model_end.total_J() - model_start.total_J();
  j["ode_mechanical_change_j"] = (end.arm_kinetic_j + end.arm_potential_j) - (start.arm_kinetic_j + start.arm_potential_j);
  j["electrical_input_j"] = end.electrical_input_j - start.electrical_input_j;
  j["copper_loss_j"] = end.motor_resistive_loss_j - start.motor_resistive_loss_j;
  j["gear_loss_j"] = end.gear_loss_j - start.gear_loss_j;
  j["drive_work_on_links_j"] = end.drive_work_on_links_j - start.drive_work_on_links_j;
  summary += "max tracking error theta " +
             format_double("%.3f", j["max_tracking_error_deg"][0].get<double>()) + " deg, phi " +
             format_double("%.3f", j["max_tracking_error_deg"][1].get<double>()) + " deg\n";
  summary += "  integral of E dt (J s): planner objective " + format_double("%.3f", plan.total_energy_integral_J_s) + ", model on the 1 ms ticks " +
             format_double("%.3f", j["model_integral_j_s"].get<double>()) + ", ODE bodies " + format_double("%.3f", j["ode_integral_j_s"].get<double>()) +
             " (kinetic part: model " + format_double("%.4f", model_kinetic_j_s) + ", ODE " + format_double("%.4f", ode_kinetic_j_s) + ")\n";
  summary += "  mechanical energy change (J): model " + format_double("%.3f", j["model_mechanical_change_j"].get<double>()) + ", ODE " +
             format_double("%.3f", j["ode_mechanical_change_j"].get<double>()) + "; motors drew " +
             format_double("%.3f", j["electrical_input_j"].get<double>()) + " J (copper loss " + format_double("%.3f", j["copper_loss_j"].get<double>()) +
             " J, gears " + format_double("%.3f", j["gear_loss_j"].get<double>()) + " J, work on the links " +
             format_double("%.3f", j["drive_work_on_links_j"].get<double>()) + " J)\n";
  return j;
}

}  // namespace

ExperimentOutput run_planner(const scenario::Scenario& sc, const Progress& progress) {
  const auto& p = sc.bhattacharyya.planner;
  const ctl::TwoLinkArmGeometry geometry = to_arm_geometry(p.arm);
  const ctl::PlannerOptions options = to_planner_options(p);
  const std::vector<ctl::ArmPose> via = via_points(p);
  ExperimentOutput out;
  out.trials_csv = "optimizer,run,energy_j_s,evaluations,iterations_max,stalled_segments,segments_beyond_limits,status\n";
  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "bhattacharyya/planner";
  out.metrics["seed"] = sc.seed;
  out.metrics["segments"] = via.size() - 1;
  out.metrics["segment_duration_s"] = p.segment_duration;
  out.metrics["energy_model"] = p.energy_model;
  out.metrics["runs"] = p.runs;
  out.metrics["limits_enforced"] = p.limits.enforce;
  out.summary = sc.name + " (bhattacharyya/planner), seed " + std::to_string(sc.seed) + ": " + std::to_string(via.size() - 1) + " segments of " +
                format_double("%g", p.segment_duration) + " s, " + p.energy_model + " energy model, " + std::to_string(p.runs) +
                " runs per optimiser, joint limits " +
                (p.limits.enforce ? "[" + format_double("%g", p.limits.lower) + ", " + format_double("%g", p.limits.upper) + "] deg and " +
                                        format_double("%g", p.limits.speed) + " deg/s enforced"
                                  : std::string("not enforced (the paper's criterion)")) +
                "\n";
  out.summary += "Table 4: energy (sum of F_K, J s) mean +- sd, objective evaluations per segment (per run) | paper energy, evaluations\n";
  ordered_json table = ordered_json::object();
  std::vector<std::pair<std::string, ctl::PlannedTrajectory>> first_plans;  // each optimiser's run 0
  const std::int64_t total = static_cast<std::int64_t>(p.optimizers.size()) * p.runs;
  std::int64_t done = 0;
  for (const std::string& name : p.optimizers) {
    std::vector<double> energy, evaluations, evaluations_per_segment;
    int failed = 0;
    std::int64_t beyond_limits = 0;
    double worst_excess_angle_deg = 0.0, worst_excess_speed_deg_s = 0.0;
    for (std::int64_t r = 0; r < p.runs; ++r) {
      report(progress, "planner runs", done++, total);
      kernel::RandomStream rng(kernel::StreamKey{.seed = sc.seed, .trial = static_cast<std::uint64_t>(r), .path = "planner/" + name});
      const ctl::SegmentOptimizer optimizer = segment_optimizer(p, name, rng);
      ctl::PlannedTrajectory plan;
      std::string status = "ok";
      try {
        plan = ctl::plan_energy_trajectory(geometry, via, options, optimizer);
      } catch (const std::exception& e) {
        status = std::string("failed: ") + e.what();
      }
      int iterations_max = 0, stalled = 0;
      for (const auto& s : plan.segments) {
        iterations_max = std::max(iterations_max, s.optimization.iterations);
        stalled += s.optimization.stop_reason == numerics::StopReason::kStalled;
      }
      const bool finite = status == "ok" && std::isfinite(plan.total_energy_integral_J_s);
      if (status == "ok" && !finite) status = "failed: energy not finite";
      if (finite) {
        energy.push_back(plan.total_energy_integral_J_s);
        evaluations.push_back(static_cast<double>(plan.total_objective_evaluations));
        evaluations_per_segment.push_back(static_cast<double>(plan.total_objective_evaluations) / static_cast<double>(plan.segments.size()));
      } else {
        ++failed;
      }
      if (r == 0) first_plans.emplace_back(name, plan);
      beyond_limits += plan.segments_beyond_limits;
      for (const auto& seg : plan.segments) {
        worst_excess_angle_deg = std::max(worst_excess_angle_deg, seg.limit_excess.angle_rad * 180.0 / ctl::kPi);
        worst_excess_speed_deg_s = std::max(worst_excess_speed_deg_s, seg.limit_excess.speed_rad_s * 180.0 / ctl::kPi);
      }
      out.trials_csv += name + "," + std::to_string(r) + "," + (finite ? format_double("%.9g", plan.total_energy_integral_J_s) : std::string()) + "," +
                        std::to_string(plan.total_objective_evaluations) + "," + std::to_string(iterations_max) + "," + std::to_string(stalled) + "," +
                        std::to_string(plan.segments_beyond_limits) + "," + status + "\n";
    }
    ordered_json row;
    row["energy_j_s"] = to_json(moments(energy));
    row["evaluations_per_run"] = to_json(moments(evaluations));
    row["evaluations_per_segment"] = moments(evaluations_per_segment).mean;
    row["failed_runs"] = failed;
    row["segments_beyond_limits"] = beyond_limits;
    row["worst_excess_angle_deg"] = worst_excess_angle_deg;
    row["worst_excess_speed_deg_s"] = worst_excess_speed_deg_s;
    const std::string paper_name = name == "de_conventional" ? std::string("de") : name;
    if (const PaperOptimizer* paper = paper_row(paper_name)) {
      row["paper"] = ordered_json{{"energy", paper->energy}, {"evaluations", paper->evaluations}};
    }
    table[name] = row;
    const Moments e = moments(energy);
    out.summary += "  " + name + std::string(16 - std::min<std::size_t>(15, name.size()), ' ') + format_double("%10.4f", e.mean) + " +- " +
                   format_double("%.4f", e.sd) + "  evaluations " + format_double("%7.0f", row["evaluations_per_segment"].get<double>()) + " (" +
                   format_double("%.0f", moments(evaluations).mean) + ")";
    if (const PaperOptimizer* paper = paper_row(paper_name)) {
      out.summary += "  |  " + format_double("%.4g", paper->energy) + ", " + format_double("%.0f", paper->evaluations);
    }
    if (failed > 0) out.summary += "  (" + std::to_string(failed) + " runs failed)";
    if (beyond_limits > 0) {
      out.summary += "  (" + std::to_string(beyond_limits) + " segments beyond the limits, at worst by " + format_double("%.3g", worst_excess_angle_deg) +
                     " deg and " + format_double("%.3g", worst_excess_speed_deg_s) + " deg/s)";
    }
    out.summary += "\n";
  }
  report(progress, "planner runs", total, total);
  out.metrics["optimizers"] = std::move(table);
  // The ODE arm follows the first optimiser's run 0, or with the limits enforced the first run 0
  // that keeps them (a plan beyond them is one the motors are not asked to follow).
  const std::pair<std::string, ctl::PlannedTrajectory>* followed = nullptr;
  for (const auto& candidate : first_plans) {
    if (candidate.second.segments.empty()) continue;
    if (!p.limits.enforce || candidate.second.segments_beyond_limits == 0) {
      followed = &candidate;
      break;
    }
  }
  if (p.ode_arm && followed != nullptr) {
    out.summary += "ODE arm along " + followed->first + "'s run 0 (" + format_double("%.1f", followed->second.duration_s()) + " s): ";
    out.metrics["ode_arm"] = follow_on_ode_arm(sc, followed->second, out.summary);
    out.metrics["ode_arm"]["plan"] = followed->first;
    // The baseline the paper cannot show: rest-to-rest cubics through the same via-points, on the
    // same arm, and what the motors draw for each.
    const ctl::PlannedTrajectory base = ctl::rest_to_rest_trajectory(geometry, via, options);
    out.summary += "ODE arm along rest-to-rest cubics through the same via-points (F " + format_double("%.3f", base.total_energy_integral_J_s) + " J s): ";
    out.metrics["ode_arm_rest_to_rest"] = follow_on_ode_arm(sc, base, out.summary);
  } else if (p.ode_arm) {
    out.summary += "ODE arm: no optimiser's run 0 keeps the joint limits; nothing followed\n";
    out.metrics["ode_arm"] = ordered_json{{"status", "skipped"}, {"reason", "no run 0 within the joint limits"}};
  }
  return out;
}

}  // namespace bcisim::run::bhattacharyya
