#pragma once
// Real polynomials in s as Eigen coefficient vectors.
//
// ORDERING: ascending powers. p(s) = c[0] + c[1] s + ... + c[n] s^n, i.e. c[i] multiplies s^i
// (the convention of Eigen's unsupported Polynomials module). numpy.roots / scipy.signal use the
// opposite (descending) order; the oracle dump reverses explicitly.
//
// A polynomial is "trimmed" when its highest coefficient is non-zero; the zero polynomial is the
// one-element vector {0}. Every operation here returns a trimmed polynomial.
#include <Eigen/Core>

#include <complex>
#include <initializer_list>
#include <vector>

namespace bcisim::plant {

using Polynomial = Eigen::VectorXd;

// Builds a polynomial from coefficients in ASCENDING order: make_polynomial({c0, c1, c2}).
Polynomial make_polynomial(std::initializer_list<double> ascending);
// From coefficients in DESCENDING order (as printed in the paper / numpy): {c_n, ..., c0}.
Polynomial polynomial_from_descending(std::initializer_list<double> descending);

// Removes highest-power coefficients with |c| <= tolerance (default: exactly zero).
Polynomial trim(const Polynomial& p, double tolerance = 0.0);
int degree(const Polynomial& p);   // degree of the trimmed polynomial; 0 for constants and zero
bool is_zero(const Polynomial& p);

Polynomial add(const Polynomial& a, const Polynomial& b);
Polynomial multiply(const Polynomial& a, const Polynomial& b);
Polynomial scale(const Polynomial& p, double factor);

std::complex<double> evaluate(const Polynomial& p, std::complex<double> s);   // Horner
double evaluate(const Polynomial& p, double s);

// Roots from the eigenvalues of the companion matrix (Eigen::EigenSolver), after exact zero roots
// (vanishing low-order coefficients) are split off and the companion matrix is balanced
// (diagonal similarity, powers of two, so it introduces no rounding). Returns degree(p) roots;
// the zero polynomial and constants have none. Order: as the solver returns them.
std::vector<std::complex<double>> roots(const Polynomial& p);

}  // namespace bcisim::plant
