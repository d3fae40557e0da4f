#pragma once
// Root locus of 1 + K G(s) = 0 and the stability margin on K (Section IV, Fig. 4: the paper finds
// the closed loop stable for 0 < K < 4.12 at λ = 0.5).
#include <complex>
#include <string>
#include <vector>

#include "models/plant/transfer_function.hpp"

namespace bcisim::plant {

// D(s) + K N(s) for G = N/D: the closed-loop characteristic polynomial of 1 + K G = 0.
Polynomial closed_loop_characteristic(const TransferFunction& open_loop, double gain);
std::vector<std::complex<double>> closed_loop_poles(const TransferFunction& open_loop,
                                                    double gain);
// max Re of the closed-loop poles, 1/s.
double max_real_part(const std::vector<std::complex<double>>& poles);
// The stability predicate used by the bisection: max Re(pole) < 0.
bool closed_loop_stable(const TransferFunction& open_loop, double gain);

struct RootLocusPoint {
  double gain = 0.0;
  // poles[b] is on branch b. Branches are continued between consecutive gains by nearest-
  // neighbour matching (greedy on the smallest distance), so a branch is a continuous curve
  // when the gain grid is fine enough.
  std::vector<std::complex<double>> poles;
};

// Closed-loop poles for each gain, in the given order. open_loop is G without the gain K.
std::vector<RootLocusPoint> root_locus(const TransferFunction& open_loop,
                                       const std::vector<double>& gains);

// gains_count gains spaced evenly from k_min to k_max (both included, count >= 2).
std::vector<double> linear_gains(double k_min, double k_max, int count);

struct StabilityMargin {
  bool ok = false;               // false: see error
  std::string error;
  double gain = 0.0;             // K*: closed loop stable for 0 < K < K* (bisection value)
  // Routh–Hurwitz verdicts just inside and just outside the margin, K*(1 ∓ 1e-6).
  bool routh_stable_below = false;
  bool routh_stable_above = false;
  // Closed-loop poles at K*: the pair on (or next to) the imaginary axis is the crossing.
  std::vector<std::complex<double>> poles_at_margin;
  double crossing_frequency_rad_s = 0.0;   // |Im| of the pole closest to the imaginary axis
  int bisection_iterations = 0;
};

// Supremum K* of the stable gain interval that starts at 0+, by bisection on
// closed_loop_stable() over (0, k_max], to an absolute gain tolerance. Assumes the loop is
// stable for small positive K (checked at K = 1e-6 k_max) and unstable at k_max
// (otherwise ok = false, "stable up to k_max"); with several stability intervals the bisection
// finds one boundary inside the first unstable bracket, which the Routh–Hurwitz cross-check at
// K*(1 ∓ 1e-6) then validates (disagreement -> ok = false with a reason). tolerance must be well
// below 1e-6 K* for that check to be meaningful; the default 1e-10 is.
StabilityMargin stability_margin_gain(const TransferFunction& open_loop, double k_max,
                                      double tolerance = 1e-10);

}  // namespace bcisim::plant
