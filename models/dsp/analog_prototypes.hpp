#pragma once
// Normalised analogue lowpass prototypes (passband edge 1 rad/s) as zeros/poles/gain.
#include "models/dsp/zpk.hpp"

namespace bcisim::dsp {

// Elliptic (Cauer) prototype of order N with rp_db passband ripple and rs_db stopband
// attenuation; the edge 1 rad/s is where the gain first drops below -rp_db. Poles and zeros from
// the Jacobi elliptic functions as in Orfanidis (2006) sec. 5 (the same construction as
// scipy.signal.ellipap): zeros j / (k sn(u_i K, k)), poles from sn/cn/dn at u_i K and at
// v0 = K r / (N K1) with r = sc^{-1}(1/eps_p, k1'). The gain makes the passband PEAK 1 as scipy
// does: DC gain 1 for odd N, 10^(-rp/20) for even N.
Zpk ellip_prototype(int order_n, double rp_db, double rs_db);

// Butterworth prototype: poles -exp(j pi m / (2N)), m = -N+1, -N+3, ..., N-1 (scipy.signal.buttap).
Zpk butter_prototype(int order_n);

// Chebyshev type I prototype with rp_db passband ripple (scipy.signal.cheb1ap): eps =
// sqrt(10^(rp/10) - 1), mu = asinh(1 / eps) / N, poles -sinh(mu + j pi m / (2N)) for the same m,
// no zeros; gain prod(-p), divided by sqrt(1 + eps^2) for even N (the passband PEAK is 1).
Zpk cheby1_prototype(int order_n, double rp_db);

}  // namespace bcisim::dsp
