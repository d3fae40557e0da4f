#include "models/ml/student_t.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bcisim::ml {
namespace {

// A(t|nu) = P(|T| <= t) as a function of theta = atan(|t| / sqrt(nu)) in [0, pi/2].
double two_sided_mass(double theta, int dof) {
  const double c = std::cos(theta);
  const double c2 = c * c;
  if (dof % 2 == 1) {
    if (dof == 1) return 2.0 * theta / std::numbers::pi;
    double term = c;
    double sum = c;
    for (int k = 3; k <= dof - 2; k += 2) {
      term *= c2 * double(k - 1) / double(k);
      sum += term;
    }
    return 2.0 / std::numbers::pi * (theta + std::sin(theta) * sum);
  }
  double term = 1.0;
  double sum = 1.0;
  for (int k = 2; k <= dof - 2; k += 2) {
    term *= c2 * double(k - 1) / double(k);
    sum += term;
  }
  return std::sin(theta) * sum;
}

void check_dof(int dof) {
  if (dof < 1) throw std::invalid_argument("student_t: dof must be >= 1");
}

}  // namespace

double student_t_cdf_integer_dof(double t, int dof) {
  check_dof(dof);
  if (std::isnan(t)) throw std::invalid_argument("student_t_cdf_integer_dof: t is NaN");
  const double theta = std::atan(std::fabs(t) / std::sqrt(double(dof)));  // atan(inf) = pi/2
  const double a = two_sided_mass(theta, dof);
  return t >= 0.0 ? 0.5 + 0.5 * a : 0.5 - 0.5 * a;
}

double student_t_quantile(double p, int dof) {
  check_dof(dof);
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p must be in (0, 1)");
  if (p == 0.5) return 0.0;
  const double mass = std::fabs(2.0 * p - 1.0);  // A(|t|) wanted
  double lo = 0.0;
  double hi = std::numbers::pi / 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // the interval cannot shrink any more
    if (two_sided_mass(mid, dof) < mass)
      lo = mid;
    else
      hi = mid;
  }
  const double t = std::sqrt(double(dof)) * std::tan(0.5 * (lo + hi));
  return p > 0.5 ? t : -t;
}

}  // namespace bcisim::ml
