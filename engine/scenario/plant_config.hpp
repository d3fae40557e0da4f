#pragma once
// The plant: armature DC motor of eq. (18) integrated by CVODE (DESIGN.md, "Motor and arm").
// Default values are Table I of Rakshit, Konar, Nagar 2020.

#include <cstdint>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

struct MotorConfig {
  double torque_constant = 0.06;        // K_T, N*m/A
  double back_emf_constant = 0.06;      // K_E, V*s/rad
  double armature_resistance = 1.2;     // R_a, ohm
  double armature_inductance = 0.020;   // L_a, H
  double rotor_inertia = 6.2e-4;        // J_m, kg*m^2
  double viscous_friction = 1e-4;       // B_m, N*m*s/rad

  bool operator==(const MotorConfig&) const = default;
};

template <class V>
void visit_fields(V& v, MotorConfig& c) {
  v.number("torque_constant", c.torque_constant,
           {.unit = "N*m/A", .min = 0, .min_exclusive = true,
            .doc = "K_T, torque constant (Table I, 'mechanical gain')"});
  v.number("back_emf_constant", c.back_emf_constant,
           {.unit = "V*s/rad", .min = 0, .min_exclusive = true,
            .doc = "K_E, back-EMF constant (Table I, 'electrical gain')"});
  v.number("armature_resistance", c.armature_resistance,
           {.unit = "ohm", .min = 0, .min_exclusive = true,
            .doc = "R_a, armature resistance (Table I)"});
  v.number("armature_inductance", c.armature_inductance,
           {.unit = "H", .min = 0, .min_exclusive = true,
            .doc = "L_a, armature inductance (Table I)"});
  v.number("rotor_inertia", c.rotor_inertia,
           {.unit = "kg*m^2", .min = 0, .min_exclusive = true,
            .doc = "J_m, rotor (armature) inertia (Table I)"});
  v.number("viscous_friction", c.viscous_friction,
           {.unit = "N*m*s/rad", .min = 0,
            .doc = "B_m, armature viscous friction (Table I); 0 for a frictionless rotor"});
}

struct SolverConfig {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  std::int64_t max_internal_steps = 100000;

  bool operator==(const SolverConfig&) const = default;
};

template <class V>
void visit_fields(V& v, SolverConfig& c) {
  v.number("relative_tolerance", c.relative_tolerance,
           {.min = 0, .min_exclusive = true, .max = 1e-2,
            .doc = "CVODE relative tolerance"});
  v.number("absolute_tolerance", c.absolute_tolerance,
           {.min = 0, .min_exclusive = true, .max = 1,
            .doc = "CVODE absolute tolerance, in the units of each state (A, rad/s)"});
  v.integer("max_internal_steps", c.max_internal_steps,
            {.min = 1, .max = 1'000'000'000,
             .doc = "CVODE internal steps allowed per communication step before failing"});
}

struct PlantConfig {
  MotorConfig motor;
  SolverConfig solver;
  double communication_step = 0.001;  // s

  bool operator==(const PlantConfig&) const = default;
};

template <class V>
void visit_fields(V& v, PlantConfig& c) {
  v.section("motor", c.motor, {.doc = "Armature-controlled DC motor, eq. (18), Table I."});
  v.section("solver", c.solver, {.doc = "CVODE (BDF, dense linear solver) settings."});
  v.number("communication_step", c.communication_step,
           {.unit = "s", .min = 1e-6, .max = 1,
            .doc = "h, the step over which the motor advances with its input held (zero-order hold) or given as a known "
                   "function of time (eq. (11) with controller.voltage_output: continuous), and the arm's coupling step"});
}

}  // namespace bcisim::scenario
