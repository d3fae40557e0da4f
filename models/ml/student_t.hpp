#pragma once
// Student t distribution with an integer number of degrees of freedom, for the 95 % confidence
// intervals of the aggregates (DESIGN.md, "Metrics"; models/control/summary_statistics). Beside
// special_functions.hpp's student_t_cdf(t, real dof) (regularised incomplete beta, for the
// p-values of the t-tests, Welch's real dof included) on purpose: for an integer dof this exact
// finite series gives the quantile by bisection to the last bit, deterministically, and the
// confidence intervals of every committed baseline are computed with it.
//
// The CDF uses the exact finite series of Abramowitz & Stegun 26.7.3-26.7.4 in
// theta = atan(t / sqrt(nu)): A(t|nu) = P(|T| <= t) is
//   nu = 1:     2 theta / pi
//   nu odd:     (2/pi) [theta + sin(theta) (cos theta + 2/3 cos^3 theta + ...
//                        + (2*4*...*(nu-3)) / (1*3*...*(nu-2)) cos^(nu-2) theta)]
//   nu even:    sin(theta) [1 + 1/2 cos^2 theta + (1*3)/(2*4) cos^4 theta + ...
//                        + (1*3*...*(nu-3)) / (2*4*...*(nu-2)) cos^(nu-2) theta]
// which is monotone in theta on [0, pi/2), so the quantile is found by bisection on theta (to
// the last representable bit; deterministic, no starting guess). Cost O(nu) per evaluation.
namespace bcisim::ml {

// P(T <= t), dof >= 1 (throws std::invalid_argument otherwise).
double student_t_cdf_integer_dof(double t, int dof);
// t with P(T <= t) = p, 0 < p < 1, dof >= 1 (throws std::invalid_argument otherwise).
// student_t_quantile(0.975, 9) = 2.2622 (the two-sided 95 % critical value).
double student_t_quantile(double p, int dof);

}  // namespace bcisim::ml
