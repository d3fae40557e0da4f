#pragma once
// CVODE settings for DcMotor. Defaults are tight enough that the 1 V step response matches the
// analytic solution of eq. (18) to better than 1e-6 relative on speed and angle over 0..3 s at
// 1 ms communication steps (tests/plant/dc_motor_test.cpp; measured worst 4e-9). Cost: about one
// CVODE step per 1 ms while the input is held, about 100 steps over the 10 ms after a jump
// (the BDF restart after CVodeReInit begins at order 1 with a tiny step).
namespace bcisim::plant {

struct SolverOptions {
  double relative_tolerance = 1e-10;   // dimensionless, applied to every state component
  // Absolute tolerance in the state's own units (A, rad/s, rad). The states are O(1e-2..1e2) in
  // SI for Table I, so one scalar suffices.
  double absolute_tolerance = 1e-12;
  // CVodeSetMaxNumSteps: internal steps allowed per advance_to() call before CV_TOO_MUCH_WORK.
  long max_internal_steps = 100000;
  int max_bdf_order = 5;               // CVODE BDF order limit (1..5)
  // The energy ledger (∫V i dt, ∫R i² dt, ...) is integrated as augmented states that take part
  // in CVODE's error test (same relative tolerance), with this absolute tolerance, J.
  double energy_absolute_tolerance = 1e-12;
};

}  // namespace bcisim::plant
