#pragma once
// Routh–Hurwitz test: are all roots of a real polynomial strictly in the open left half plane?
//
// The Routh array is built from the DESCENDING coefficients a_n .. a_0 (row 0: a_n, a_{n-2}, ..;
// row 1: a_{n-1}, a_{n-3}, ..). The polynomial is Hurwitz iff every first-column entry is
// non-zero and of one sign. A (numerically) zero first-column entry means a root on the imaginary
// axis or a symmetric root pair: the polynomial is then NOT strictly stable, so the test stops
// there and reports `degenerate` (the ε-substitution / auxiliary-polynomial tricks would only be
// needed to COUNT right-half-plane roots, which this predicate does not need).
#include <Eigen/Core>

#include "models/plant/polynomial.hpp"

namespace bcisim::plant {

struct RouthHurwitzResult {
  // (n+1) x ceil((n+1)/2) array, rows beyond a degenerate row left as zeros. Leading coefficient
  // made positive first (multiplying by -1 does not move roots).
  Eigen::MatrixXd array;
  bool stable = false;          // all roots in Re s < 0
  bool degenerate = false;      // a first-column entry was zero (|x| <= tolerance · row scale)
  int degenerate_row = -1;      // row index of that entry, or -1
  int sign_changes = 0;         // = number of right-half-plane roots when !degenerate
};

// relative_zero_tolerance: an entry counts as zero when |x| <= tol · max|entries of the two rows
// it was computed from|. Cancellation can only lose precision relative to that scale.
RouthHurwitzResult routh_hurwitz(const Polynomial& p, double relative_zero_tolerance = 1e-12);

bool routh_hurwitz_stable(const Polynomial& p);

}  // namespace bcisim::plant
