#pragma once
// Special functions for the statistical tests (Friedman critical value, t-test p-value), written
// here (no Boost): regularised incomplete gamma P(a, x) by its series for x < a + 1 and by the
// Legendre continued fraction (modified Lentz) otherwise; regularised incomplete beta I_x(a, b)
// by its continued fraction (modified Lentz), using the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) for
// x > (a + 1) / (a + b + 2) where the fraction converges fast. log-gamma is std::lgamma.
// Relative accuracy ~1e-15 in the tested range; the oracle compares with scipy.stats.
namespace bcisim::ml {

double regularized_gamma_p(double a, double x);  // P(a, x), a > 0, x >= 0
double regularized_gamma_q(double a, double x);  // 1 - P(a, x)
double regularized_beta(double x, double a, double b);  // I_x(a, b), 0 <= x <= 1

double chi_square_cdf(double x, double dof);
// Quantile: bracketing bisection safeguarded Newton on chi_square_cdf(x) = p, 0 < p < 1.
double chi_square_quantile(double p, double dof);
double student_t_cdf(double t, double dof);
// Two-sided p-value P(|T| >= |t|) = I_{dof/(dof+t^2)}(dof/2, 1/2).
double student_t_two_sided_p(double t, double dof);

}  // namespace bcisim::ml
