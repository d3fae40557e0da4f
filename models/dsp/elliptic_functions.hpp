#pragma once
// Complete elliptic integral K, Jacobi elliptic functions sn/cn/dn, the inverse of sn by descending
// Landen transformations, and the solution of the elliptic degree equation by nomes. All in terms
// of the PARAMETER m = k^2 (scipy.special's convention), 0 <= m < 1.
//
// Written by hand for the elliptic filter design (iir_design.hpp): no C++ library packaged in
// Debian designs Cauer filters in double precision (liquid-dsp works in float), and Boost.Math's
// elliptic functions would be a dependency for four small routines. The methods follow
// Abramowitz & Stegun 17.6 / 16.4 (arithmetic-geometric mean) and S. J. Orfanidis, "Lecture Notes
// on Elliptic Filter Design" (2006), sections 3-6 (Landen, nome series, eq. (49) and (56)).
#include <complex>

namespace bcisim::dsp {

// K(m) = pi / (2 AGM(1, sqrt(1 - m))) (A&S 17.6). Loses accuracy as m -> 1; use
// ellipk_complement() when 1 - m is what is known.
double ellipk(double m);

// K(1 - m1) computed from m1 directly (scipy.special.ellipkm1): accurate for tiny m1, which is
// the case of the selectivity parameter k1^2 = eps_p^2 / eps_s^2 ~ 1e-7 of a 60 dB filter.
double ellipk_complement(double m1);

struct JacobiElliptic {
  double sn;
  double cn;
  double dn;
  double phi;  // amplitude, sn = sin(phi), cn = cos(phi)
};

// Descending AGM (A&S 16.4): phi_N = 2^N a_N u, then phi_{n-1} = (phi_n + asin(c_n/a_n sin phi_n))/2.
JacobiElliptic ellipj(double u, double m);

// Inverse of w = sn(u, m) for complex w by descending Landen transformations (Orfanidis eq. (56)):
// k_{n+1} = (k_n / (1 + k_n'))^2, w_{n+1} = 2 w_n / ((1 + k_{n+1}) (1 + sqrt(1 - k_n^2 w_n^2))),
// u = K(m) (2/pi) asin(w_inf).
std::complex<double> inverse_sn(std::complex<double> w, double m);

// Solves the degree equation N K'(m)/K(m) = K'(m1)/K(m1) for m (Orfanidis eq. (49)) through the
// nomes q = q1^(1/N), q1 = exp(-pi K'(m1)/K(m1)), and the theta-series
// k = 4 sqrt(q) (sum_{j>=0} q^{j(j+1)} / (1 + 2 sum_{j>=1} q^{j^2}))^2, returned as m = k^2.
double elliptic_degree(int order_n, double m1);

}  // namespace bcisim::dsp
