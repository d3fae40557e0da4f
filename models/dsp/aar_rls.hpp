#pragma once
// Adaptive autoregressive (AAR) parameters by recursive least squares, in the style of Schlögl's
// aar.m with the RLS update (A. Schlögl, "The electroencephalogram and the adaptive
// autoregressive model", PhD thesis, TU Graz, 2000), used for the P300 features of Rakshit et al.
// 2020, Sec. III.D: order p = 6, update coefficient UC = 0.008 (memory about 1/UC = 125 samples).
//
// Exponentially weighted RLS with forgetting factor lambda = 1 - UC. With the regressor
// phi(t) = [y(t-1) ... y(t-p)] (samples before the start are 0) and theta = -a:
//   e(t)     = y(t) - theta(t-1)' phi(t)                 (a-priori prediction error)
//   k(t)     = P phi / (lambda + phi' P phi)
//   theta(t) = theta(t-1) + k(t) e(t)
//   P(t)     = (P - P phi phi' P / (lambda + phi' P phi)) / lambda
// Initialisation: theta(0) = 0 and P(0) = initial_covariance * I (Schlögl's default A0 = I,
// a0 = 0). P is updated in the symmetric form above, so it stays exactly symmetric.
// Coefficients are reported in the sign convention of eq. (2): y(n) = -sum a(k) y(n-k) + e(n).
#include <Eigen/Core>

namespace bcisim::dsp {

struct AarOptions {
  int order = 6;                     // p, paper Sec. III.D
  double update_coefficient = 0.008;  // UC, paper Sec. III.D; lambda = 1 - UC
  double initial_covariance = 1.0;    // P(0) = initial_covariance * I
};

class AarRls {
 public:
  explicit AarRls(const AarOptions& options = {});

  // Feeds one sample; returns the a-priori prediction error e(t). No allocation.
  double update(double y);
  void reset();

  // a(1..p) after the last update, eq. (2) convention.
  Eigen::VectorXd coefficients() const { return -theta_; }
  const AarOptions& options() const { return options_; }

 private:
  AarOptions options_;
  double lambda_;
  Eigen::VectorXd theta_;    // -a
  Eigen::MatrixXd p_;        // inverse correlation estimate
  Eigen::VectorXd phi_;      // [y(t-1) ... y(t-p)]
  Eigen::VectorXd p_phi_;    // scratch: P phi
};

// Coefficient trajectory of a signal: column t holds a(1..p) after sample t (p x n).
Eigen::MatrixXd aar_rls(const Eigen::Ref<const Eigen::VectorXd>& y, const AarOptions& options = {});

}  // namespace bcisim::dsp
