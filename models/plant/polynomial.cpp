#include "models/plant/polynomial.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace bcisim::plant {

Polynomial make_polynomial(std::initializer_list<double> ascending) {
  Polynomial p(static_cast<Eigen::Index>(ascending.size()));
  Eigen::Index i = 0;
  for (double c : ascending) p[i++] = c;
  return trim(p);
}

Polynomial polynomial_from_descending(std::initializer_list<double> descending) {
  const auto n = static_cast<Eigen::Index>(descending.size());
  Polynomial p(n);
  Eigen::Index i = n - 1;
  for (double c : descending) p[i--] = c;
  return trim(p);
}

Polynomial trim(const Polynomial& p, double tolerance) {
  Eigen::Index n = p.size();
  while (n > 1 && std::abs(p[n - 1]) <= tolerance) --n;
  if (n == 0) return Polynomial::Zero(1);
  if (n == 1 && std::abs(p[0]) <= tolerance) return Polynomial::Zero(1);
  return p.head(n);
}

int degree(const Polynomial& p) { return static_cast<int>(trim(p).size()) - 1; }

bool is_zero(const Polynomial& p) {
  const Polynomial t = trim(p);
  return t.size() == 1 && t[0] == 0.0;
}

Polynomial add(const Polynomial& a, const Polynomial& b) {
  Polynomial r = Polynomial::Zero(std::max(a.size(), b.size()));
  r.head(a.size()) += a;
  r.head(b.size()) += b;
  return trim(r);
}

Polynomial multiply(const Polynomial& a, const Polynomial& b) {
  if (a.size() == 0 || b.size() == 0) return Polynomial::Zero(1);
  Polynomial r = Polynomial::Zero(a.size() + b.size() - 1);
  for (Eigen::Index i = 0; i < a.size(); ++i)
    for (Eigen::Index j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return trim(r);
}

Polynomial scale(const Polynomial& p, double factor) { return trim(p * factor); }

std::complex<double> evaluate(const Polynomial& p, std::complex<double> s) {
  std::complex<double> acc = 0.0;
  for (Eigen::Index i = p.size(); i-- > 0;) acc = acc * s + p[i];
  return acc;
}

double evaluate(const Polynomial& p, double s) {
  double acc = 0.0;
  for (Eigen::Index i = p.size(); i-- > 0;) acc = acc * s + p[i];
  return acc;
}

namespace {

// Parlett–Reinsch balancing with radix 2: D^-1 A D with D diagonal powers of two, so rows and
// columns get comparable norms. The coefficients of eq. (18) span 1e-5..1e-3 (and the closed
// loop with K more), so the unbalanced companion matrix is badly scaled.
void balance(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0;
      double r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(a(j, i));
        r += std::abs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double s = c + r;
      double cc = c;
      double rr = r;
      while (cc < rr / 2.0) { cc *= 2.0; rr /= 2.0; f *= 2.0; }
      while (cc >= rr * 2.0) { cc /= 2.0; rr *= 2.0; f /= 2.0; }
      if ((cc + rr) < 0.95 * s && f != 1.0) {
        converged = false;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
}

}  // namespace

std::vector<std::complex<double>> roots(const Polynomial& p_in) {
  const Polynomial p = trim(p_in);
  std::vector<std::complex<double>> out;
  if (p.size() <= 1) return out;
  // Exact zero roots: p(s) = s^k q(s).
  Eigen::Index k = 0;
  while (k < p.size() - 1 && p[k] == 0.0) ++k;
  for (Eigen::Index i = 0; i < k; ++i) out.emplace_back(0.0, 0.0);
  const Polynomial q = p.tail(p.size() - k);
  const Eigen::Index n = q.size() - 1;
  if (n == 0) return out;
  if (n == 1) {
    out.emplace_back(-q[0] / q[1], 0.0);
    return out;
  }
  // Companion matrix of the monic q: last row -q_i/q_n, ones on the super-diagonal.
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) c(i, i + 1) = 1.0;
  for (Eigen::Index j = 0; j < n; ++j) c(n - 1, j) = -q[j] / q[n];
  balance(c);
  Eigen::EigenSolver<Eigen::MatrixXd> solver(c, /*computeEigenvectors=*/false);
  const auto& ev = solver.eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) out.push_back(ev[i]);
  return out;
}

}  // namespace bcisim::plant
