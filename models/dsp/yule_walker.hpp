#pragma once
// Yule-Walker autoregressive estimation by Levinson-Durbin (Rakshit et al. 2020, Sec. III.B.2).
//
// Sign convention of eq. (2)-(3): y(n) = -sum_{k=1..p} a(k) y(n-k) + e(n), i.e.
// H(z) = 1 / (1 + sum a(k) z^-k). statsmodels' yule_walker returns rho = -a (the "+" convention)
// and sigma as a STANDARD DEVIATION; here noise_variance is the VARIANCE sigma^2 of e(n)
// (as spectrum.aryule). Autocorrelation is the biased estimate r(k) = (1/N) sum x(n) x(n+k)
// (statsmodels method='mle'), which keeps the Toeplitz matrix positive definite and the model
// stable.
#include <Eigen/Core>

namespace bcisim::dsp {

struct ArModel {
  Eigen::VectorXd a;            // a(1..p), eq. (2) convention
  double noise_variance = 0.0;  // sigma^2 of e(n), in signal units squared
};

// r(0..max_lag) of x (optionally demeaned), biased normalisation 1/N.
Eigen::VectorXd autocorrelation_biased(const Eigen::Ref<const Eigen::VectorXd>& x, int max_lag,
                                       bool demean = true);

// Levinson-Durbin recursion on r(0..p): O(p^2) solution of the Toeplitz normal equations.
// Throws if r(0) <= 0 or the recursion meets a non-positive prediction error (singular).
ArModel levinson_durbin(const Eigen::Ref<const Eigen::VectorXd>& r, int order);

// yule_walker(x, order, method='mle', demean=demean) in eq. (2) convention.
ArModel yule_walker(const Eigen::Ref<const Eigen::VectorXd>& x, int order, bool demean = true);

}  // namespace bcisim::dsp
