#include "models/dsp/analog_prototypes.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "models/dsp/elliptic_functions.hpp"

namespace bcisim::dsp {
namespace {

using Complex = std::complex<double>;

// Threshold below which sn(0) = 0 is treated as zero (the odd-order real pole has no finite
// zero), as scipy's EPSILON = 2e-16.
constexpr double kZeroSn = 2e-16;

// 10^(x) - 1 without cancellation for small x (ripple 0.1 dB -> x = 0.01).
double pow10m1(double x) { return std::expm1(std::numbers::ln10 * x); }

}  // namespace

Zpk ellip_prototype(int order_n, double rp_db, double rs_db) {
  if (order_n < 1) throw std::invalid_argument("ellip_prototype: order must be >= 1");
  if (!(rp_db > 0.0) || !(rs_db > rp_db)) {
    throw std::invalid_argument("ellip_prototype: need 0 < rp_db < rs_db");
  }
  Zpk out;
  const double eps_sq = pow10m1(0.1 * rp_db);  // eps_p^2
  if (order_n == 1) {
    // First order: a single real pole at -1/eps_p and no finite zero; DC gain 1.
    const double p = -std::sqrt(1.0 / eps_sq);
    out.poles.push_back(p);
    out.gain = -p;
    return out;
  }
  const double eps = std::sqrt(eps_sq);
  const double m1 = eps_sq / pow10m1(0.1 * rs_db);  // selectivity k1^2 = eps_p^2 / eps_s^2
  const double capk1 = ellipk(m1);
  const double m = elliptic_degree(order_n, m1);  // k^2 from the degree equation
  const double capk = ellipk(m);

  // u_i = i/N for i = 1 - N%2, 3 - N%2, ... < N (Orfanidis eq. (53): i = 2l - 1 or 2l).
  std::vector<JacobiElliptic> at_u;
  for (int i = 1 - order_n % 2; i < order_n; i += 2) at_u.push_back(ellipj(i * capk / order_n, m));

  const double sqrt_m = std::sqrt(m);
  std::vector<Complex> zeros;
  for (const auto& e : at_u) {
    if (std::abs(e.sn) > kZeroSn) zeros.push_back(Complex(0.0, 1.0 / (sqrt_m * e.sn)));
  }
  const std::size_t nz = zeros.size();
  for (std::size_t i = 0; i < nz; ++i) zeros.push_back(std::conj(zeros[i]));

  // v0 = K r / (N K1), r the real solution of sc(r, 1 - m1) = 1/eps_p; sc(r, 1-m1) =
  // -j sn(j r, m1) turns it into an inverse sn with imaginary argument.
  const Complex jr = inverse_sn(Complex(0.0, 1.0 / eps), m1);
  if (std::abs(jr.real()) > 1e-14) throw std::runtime_error("ellip_prototype: complex sc^-1");
  const double v0 = capk * jr.imag() / (order_n * capk1);
  const JacobiElliptic ev = ellipj(v0, 1.0 - m);

  std::vector<Complex> poles;
  for (const auto& e : at_u) {
    const double d_sv = e.dn * ev.sn;
    poles.push_back(-Complex(e.cn * e.dn * ev.sn * ev.cn, e.sn * ev.dn) / (1.0 - d_sv * d_sv));
  }
  const std::size_t np = poles.size();
  if (order_n % 2 == 1) {
    // The odd pole (u = 0) is real: conjugate only the complex ones (scipy's relative test).
    double norm_sq = 0.0;
    for (const auto& p : poles) norm_sq += std::norm(p);
    const double threshold = kZeroSn * std::sqrt(norm_sq);
    for (std::size_t i = 0; i < np; ++i) {
      if (std::abs(poles[i].imag()) > threshold) poles.push_back(std::conj(poles[i]));
    }
  } else {
    for (std::size_t i = 0; i < np; ++i) poles.push_back(std::conj(poles[i]));
  }

  Complex prod_p = 1.0;
  for (const auto& p : poles) prod_p *= -p;
  Complex prod_z = 1.0;
  for (const auto& z : zeros) prod_z *= -z;
  double gain = (prod_p / prod_z).real();
  // Even order: the gain at DC is a ripple minimum, so the peak (1) lies in the passband.
  if (order_n % 2 == 0) gain /= std::sqrt(1.0 + eps_sq);
  out.zeros = std::move(zeros);
  out.poles = std::move(poles);
  out.gain = gain;
  return out;
}

Zpk butter_prototype(int order_n) {
  if (order_n < 1) throw std::invalid_argument("butter_prototype: order must be >= 1");
  Zpk out;
  for (int m = -order_n + 1; m < order_n; m += 2) {
    out.poles.push_back(-std::exp(Complex(0.0, std::numbers::pi * m / (2.0 * order_n))));
  }
  out.gain = 1.0;
  return out;
}

Zpk cheby1_prototype(int order_n, double rp_db) {
  if (order_n < 1) throw std::invalid_argument("cheby1_prototype: order must be >= 1");
  if (!(rp_db > 0.0) || !std::isfinite(rp_db)) throw std::invalid_argument("cheby1_prototype: the ripple must be finite and > 0 dB");
  const double eps = std::sqrt(std::pow(10.0, 0.1 * rp_db) - 1.0);
  const double mu = std::asinh(1.0 / eps) / order_n;
  Zpk out;
  Complex product(1.0, 0.0);
  for (int m = -order_n + 1; m < order_n; m += 2) {
    const Complex p = -std::sinh(Complex(mu, std::numbers::pi * m / (2.0 * order_n)));
    out.poles.push_back(p);
    product *= -p;
  }
  out.gain = product.real();
  if (order_n % 2 == 0) out.gain /= std::sqrt(1.0 + eps * eps);
  return out;
}

}  // namespace bcisim::dsp
