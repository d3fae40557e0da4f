#include "models/dsp/elliptic_functions.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace bcisim::dsp {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxAgmSteps = 64;

// Arithmetic-geometric mean of a and b (both > 0); quadratic convergence, ~6 steps in double.
double agm(double a, double b) {
  for (int i = 0; i < kMaxAgmSteps; ++i) {
    if (std::abs(a - b) <= kEps * a) return (a + b) / 2.0;
    const double a_next = (a + b) / 2.0;
    b = std::sqrt(a * b);
    a = a_next;
  }
  return a;
}

}  // namespace

double ellipk(double m) {
  if (!(m < 1.0) || m < 0.0) throw std::domain_error("ellipk: parameter m must be in [0, 1)");
  return std::numbers::pi / (2.0 * agm(1.0, std::sqrt(1.0 - m)));
}

double ellipk_complement(double m1) {
  if (!(m1 > 0.0) || m1 > 1.0) throw std::domain_error("ellipk_complement: m1 must be in (0, 1]");
  // K(1 - m1) = pi / (2 AGM(1, sqrt(m1))): the complementary modulus enters directly.
  return std::numbers::pi / (2.0 * agm(1.0, std::sqrt(m1)));
}

JacobiElliptic ellipj(double u, double m) {
  if (m < 0.0 || m > 1.0) throw std::domain_error("ellipj: parameter m must be in [0, 1]");
  if (m == 0.0) return {std::sin(u), std::cos(u), 1.0, u};
  if (m == 1.0) {
    const double sech = 1.0 / std::cosh(u);
    return {std::tanh(u), sech, sech, 2.0 * std::atan(std::exp(u)) - std::numbers::pi / 2.0};
  }
  // Descending AGM sequence with c_n = (a_{n-1} - b_{n-1}) / 2, stopped when c_n / a_n < eps.
  double a[kMaxAgmSteps + 1];
  double c[kMaxAgmSteps + 1];
  a[0] = 1.0;
  double b = std::sqrt(1.0 - m);
  c[0] = std::sqrt(m);
  double two_n = 1.0;
  int n = 0;
  while (std::abs(c[n] / a[n]) > kEps) {
    if (n == kMaxAgmSteps) throw std::runtime_error("ellipj: AGM did not converge");
    a[n + 1] = (a[n] + b) / 2.0;
    c[n + 1] = (a[n] - b) / 2.0;
    b = std::sqrt(a[n] * b);
    two_n *= 2.0;
    ++n;
  }
  double phi = two_n * a[n] * u;
  double phi_prev = phi;
  for (; n > 0; --n) {
    phi_prev = phi;
    phi = (std::asin(c[n] * std::sin(phi) / a[n]) + phi) / 2.0;
  }
  const double sn = std::sin(phi);
  const double cn = std::cos(phi);
  // dn = cos(phi_0) / cos(phi_1 - phi_0) (A&S 16.4.4 rearranged; cephes and scipy evaluate it so).
  // Near phi_0 = pi/2 (u near K) both cosines vanish and the ratio loses its digits; there
  // dn = sqrt(1 - m sn^2) is accurate instead.
  const double den = std::cos(phi_prev - phi);
  const double dn = std::abs(den) > 1e-3 ? cn / den : std::sqrt(1.0 - m * sn * sn);
  return {sn, cn, dn, phi};
}

std::complex<double> inverse_sn(std::complex<double> w, double m) {
  if (m < 0.0 || m >= 1.0) throw std::domain_error("inverse_sn: parameter m must be in [0, 1)");
  constexpr int kMaxLanden = 16;  // k shrinks as k^2/4 per step: 5 steps reach 0 for k < 0.99
  std::vector<double> ks{std::sqrt(m)};
  while (ks.back() != 0.0) {
    if (static_cast<int>(ks.size()) > kMaxLanden) {
      throw std::runtime_error("inverse_sn: Landen transformation did not converge");
    }
    const double k = ks.back();
    const double k_prime = std::sqrt((1.0 - k) * (1.0 + k));
    // (k / (1 + k'))^2 equals (1 - k') / (1 + k') without the cancellation of 1 - k' for small k.
    const double r = k / (1.0 + k_prime);
    ks.push_back(r * r);
  }
  double capk = std::numbers::pi / 2.0;
  for (std::size_t i = 1; i < ks.size(); ++i) capk *= 1.0 + ks[i];
  for (std::size_t i = 0; i + 1 < ks.size(); ++i) {
    const std::complex<double> kw = ks[i] * w;
    w = 2.0 * w / ((1.0 + ks[i + 1]) * (1.0 + std::sqrt(1.0 - kw * kw)));
  }
  return capk * (2.0 / std::numbers::pi) * std::asin(w);
}

double elliptic_degree(int order_n, double m1) {
  if (order_n < 1) throw std::domain_error("elliptic_degree: order must be >= 1");
  const double k1 = ellipk(m1);
  const double k1_prime = ellipk_complement(m1);
  const double q1 = std::exp(-std::numbers::pi * k1_prime / k1);
  const double q = std::pow(q1, 1.0 / order_n);
  // Theta series; q <= 0.2 for any realisable filter, so 8 terms are far below rounding.
  constexpr int kTerms = 8;
  double num = 0.0;
  double den = 0.0;
  for (int j = 0; j < kTerms; ++j) num += std::pow(q, j * (j + 1));
  for (int j = 1; j <= kTerms; ++j) den += std::pow(q, j * j);
  den = 1.0 + 2.0 * den;
  const double ratio = num / den;
  return 16.0 * q * ratio * ratio * ratio * ratio;
}

}  // namespace bcisim::dsp
