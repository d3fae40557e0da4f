#include "engine/run/bhattacharyya/planner_options.hpp"

#include <stdexcept>

#include "models/numerics/differential_evolution.hpp"
#include "models/numerics/invasive_weed.hpp"
#include "models/numerics/particle_swarm.hpp"

namespace bcisim::run::bhattacharyya {

namespace ctl = control::bhattacharyya;

ctl::TwoLinkArmGeometry to_arm_geometry(const scenario::bhattacharyya::ArmModelConfig& c) {
  ctl::TwoLinkArmGeometry g;
  g.upper_length_m = c.upper_length;
  g.upper_mass_kg = c.upper_mass;
  g.fore_length_m = c.fore_length;
  g.fore_mass_kg = c.fore_mass;
  g.base_height_m = c.base_height;
  g.z_axis = c.z_axis == scenario::bhattacharyya::ZAxis::kUp ? ctl::ZAxis::kUp : ctl::ZAxis::kDown;
  return g;
}

ctl::EnergyModel to_energy_model(const std::string& name) {
  if (name == "derived") return ctl::EnergyModel::kDerived;
  if (name == "printed") return ctl::EnergyModel::kPrinted;
  throw std::invalid_argument("planner.energy_model: unknown " + name);
}

ctl::PlannerOptions to_planner_options(const scenario::bhattacharyya::PlannerConfig& c) {
  ctl::PlannerOptions o;
  o.segment_duration_s = c.segment_duration;
  o.energy_model = to_energy_model(c.energy_model);
  o.search_box.search_half_width_factor = c.search_half_width_factor;
  o.quadrature.absolute_tolerance = c.quadrature_tolerance;
  o.limits.enforce = c.limits.enforce;
  o.limits.lower_rad = c.limits.lower * ctl::kPi / 180.0;
  o.limits.upper_rad = c.limits.upper * ctl::kPi / 180.0;
  o.limits.speed_rad_s = c.limits.speed * ctl::kPi / 180.0;
  o.limits.penalty_J_s = c.limits.penalty;
  return o;
}

std::vector<ctl::ArmPose> via_points(const scenario::bhattacharyya::PlannerConfig& c) {
  std::vector<ctl::ArmPose> v;
  for (std::size_t i = 0; i < c.via_theta.size() && i < c.via_phi.size(); ++i) v.push_back(ctl::ArmPose::from_deg(c.via_theta[i], c.via_phi[i]));
  return v;
}

ctl::SegmentOptimizer segment_optimizer(const scenario::bhattacharyya::PlannerConfig& c, const std::string& name, kernel::RandomStream& rng) {
  numerics::StoppingOptions stopping;
  stopping.max_iterations = static_cast<int>(c.max_iterations);
  stopping.stall_iterations = static_cast<int>(c.stall_iterations);
  if (name == "de" || name == "de_conventional") {
    numerics::DifferentialEvolutionOptions o;
    o.population_size = static_cast<int>(c.de.population);
    o.scale_factor = name == "de" ? c.de.scale_factor : c.de.conventional_scale_factor;
    o.crossover_rate = c.de.crossover;
    o.stopping = stopping;
    return [o, &rng](const numerics::Objective& f, const numerics::SearchBounds& b) { return numerics::minimize_differential_evolution(f, b, o, rng); };
  }
  if (name == "pso") {
    numerics::ParticleSwarmOptions o;
    o.swarm_size = static_cast<int>(c.pso.swarm);
    o.inertia_weight = c.pso.inertia;
    o.cognitive_weight = c.pso.cognitive;
    o.social_weight = c.pso.social;
    o.stopping = stopping;
    return [o, &rng](const numerics::Objective& f, const numerics::SearchBounds& b) { return numerics::minimize_particle_swarm(f, b, o, rng); };
  }
  if (name == "iwo") {
    numerics::InvasiveWeedOptions o;
    o.initial_population = static_cast<int>(c.iwo.initial_population);
    o.max_population = static_cast<int>(c.iwo.max_population);
    o.min_seeds = static_cast<int>(c.iwo.min_seeds);
    o.max_seeds = static_cast<int>(c.iwo.max_seeds);
    o.modulation_index = c.iwo.modulation_index;
    o.initial_sd_fraction = c.iwo.initial_sd;
    o.final_sd_fraction = c.iwo.final_sd;
    o.stopping = stopping;
    return [o, &rng](const numerics::Objective& f, const numerics::SearchBounds& b) { return numerics::minimize_invasive_weed(f, b, o, rng); };
  }
  throw std::invalid_argument("planner.optimizers: unknown " + name);
}

}  // namespace bcisim::run::bhattacharyya
