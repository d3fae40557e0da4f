#include "models/plant/routh_hurwitz.hpp"

#include <algorithm>
#include <cmath>

namespace bcisim::plant {

RouthHurwitzResult routh_hurwitz(const Polynomial& p_in, double relative_zero_tolerance) {
  RouthHurwitzResult r;
  const Polynomial p = trim(p_in);
  const int n = degree(p);
  const Eigen::Index cols = (n + 2) / 2;
  r.array = Eigen::MatrixXd::Zero(n + 1, cols);
  if (n == 0) {
    // A non-zero constant has no roots (vacuously stable); the zero polynomial is not.
    r.array(0, 0) = p[0];
    r.stable = p[0] != 0.0;
    r.degenerate = p[0] == 0.0;
    r.degenerate_row = r.degenerate ? 0 : -1;
    return r;
  }
  const double sign = p[n] < 0.0 ? -1.0 : 1.0;
  // Descending coefficient k (a_{n-k}) goes to row k % 2, column k / 2.
  for (int k = 0; k <= n; ++k) r.array(k % 2, k / 2) = sign * p[n - k];

  for (int row = 2; row <= n; ++row) {
    const double pivot = r.array(row - 1, 0);
    const double scale = std::max(r.array.row(row - 1).cwiseAbs().maxCoeff(),
                                  r.array.row(row - 2).cwiseAbs().maxCoeff());
    if (std::abs(pivot) <= relative_zero_tolerance * scale) {
      r.degenerate = true;
      r.degenerate_row = row - 1;
      break;
    }
    for (Eigen::Index j = 0; j + 1 < cols; ++j) {
      r.array(row, j) = (pivot * r.array(row - 2, j + 1) - r.array(row - 2, 0) *
                         r.array(row - 1, j + 1)) / pivot;
    }
  }
  if (!r.degenerate) {
    // The last row (s^0) is a single entry; check it as well.
    const double scale = std::max(r.array.row(n).cwiseAbs().maxCoeff(),
                                  n >= 1 ? r.array.row(n - 1).cwiseAbs().maxCoeff() : 0.0);
    if (std::abs(r.array(n, 0)) <= relative_zero_tolerance * scale) {
      r.degenerate = true;
      r.degenerate_row = n;
    }
  }
  if (r.degenerate) {
    r.stable = false;
    return r;
  }
  for (int row = 1; row <= n; ++row) {
    if ((r.array(row, 0) > 0.0) != (r.array(row - 1, 0) > 0.0)) ++r.sign_changes;
  }
  r.stable = r.sign_changes == 0;
  return r;
}

bool routh_hurwitz_stable(const Polynomial& p) { return routh_hurwitz(p).stable; }

}  // namespace bcisim::plant
