#pragma once
// Unit-step response of a linear transfer function and its time-domain metrics (Section VII:
// peak overshoot M_p, 2 % settling time t_s, steady-state error e_ss; Table X).
//
// Method (exact at the sample times, no ODE solver): the monic transfer function is realised in
// controllable canonical form (A, B, C, D) and discretised with the matrix exponential of the
// augmented matrix [[A, B], [0, 0]] dt (Eigen unsupported MatrixFunctions, Padé with scaling and
// squaring). For a step input, which is constant between samples, the zero-order-hold recursion
// x_{k+1} = Ad x_k + Bd is then the exact solution at t_k = k dt; the only error is rounding.
#include <string>
#include <vector>

#include "models/plant/transfer_function.hpp"

namespace bcisim::plant {

struct StepResponse {
  bool ok = false;
  std::string error;               // e.g. improper transfer function
  std::vector<double> time_s;      // t_k = k dt, k = 0..N, N = round(t_end / dt)
  std::vector<double> output;      // y(t_k) for a unit step applied at t = 0
};

// tf must be proper (deg N <= deg D); t_end_s > 0, 0 < dt_s <= t_end_s.
StepResponse step_response(const TransferFunction& tf, double t_end_s, double dt_s);

struct StepMetrics {
  // False when a closed-loop pole has Re >= 0 (or the response could not be computed): the other
  // fields are then 0 and must not be read as performance figures (never NaN).
  bool stable = false;
  // Reference for overshoot, rise and settling: the final value y(∞) = T(0) from the transfer
  // function (exactly 1 for the type-1 loops of the paper, where G2 has a pole at s = 0).
  double final_value = 0.0;
  double peak_value = 0.0;
  double peak_time_s = 0.0;
  double peak_overshoot_pct = 0.0;   // 100 (peak - final) / |final|, 0 when no overshoot
  double rise_time_10_90_s = 0.0;    // between the first crossings of 10 % and 90 % of final
  // Last time the response is outside final ± 2 % (linear interpolation between the samples
  // around the last exit from the band). settled = false when the last sample is still outside;
  // settling_time_2pct_s is then t_end.
  double settling_time_2pct_s = 0.0;
  bool settled = false;
  // Against the desired value 1 (unit step) at the end of the window: |1 - y(t_end)|.
  double steady_state_error = 0.0;       // fraction of the step
  double steady_state_error_pct = 0.0;   // %
  double t_end_s = 0.0;
};

StepMetrics step_metrics(const TransferFunction& tf, const StepResponse& response);
// Convenience: step_response() then step_metrics().
StepMetrics step_metrics(const TransferFunction& tf, double t_end_s, double dt_s);

}  // namespace bcisim::plant
