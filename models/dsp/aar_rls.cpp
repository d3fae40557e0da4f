#include "models/dsp/aar_rls.hpp"

#include <stdexcept>

namespace bcisim::dsp {

AarRls::AarRls(const AarOptions& options) : options_(options) {
  if (options_.order < 1) throw std::invalid_argument("AarRls: order must be >= 1");
  if (!(options_.update_coefficient > 0.0) || !(options_.update_coefficient < 1.0)) {
    throw std::invalid_argument("AarRls: update coefficient must be in (0, 1)");
  }
  if (!(options_.initial_covariance > 0.0)) {
    throw std::invalid_argument("AarRls: initial covariance must be positive");
  }
  lambda_ = 1.0 - options_.update_coefficient;
  reset();
}

void AarRls::reset() {
  const int p = options_.order;
  theta_ = Eigen::VectorXd::Zero(p);
  p_ = Eigen::MatrixXd::Identity(p, p) * options_.initial_covariance;
  phi_ = Eigen::VectorXd::Zero(p);
  p_phi_ = Eigen::VectorXd::Zero(p);
}

double AarRls::update(double y) {
  const Eigen::Index p = options_.order;
  const double e = y - theta_.dot(phi_);
  p_phi_.noalias() = p_ * phi_;
  const double denom = lambda_ + phi_.dot(p_phi_);
  theta_ += p_phi_ * (e / denom);
  for (Eigen::Index j = 0; j < p; ++j) {
    for (Eigen::Index i = 0; i < p; ++i) {
      p_(i, j) = (p_(i, j) - p_phi_(i) * p_phi_(j) / denom) / lambda_;
    }
  }
  // Shift the regressor: phi = [y(t), y(t-1), ..., y(t-p+1)] for the next sample.
  for (Eigen::Index k = p - 1; k > 0; --k) phi_(k) = phi_(k - 1);
  phi_(0) = y;
  return e;
}

Eigen::MatrixXd aar_rls(const Eigen::Ref<const Eigen::VectorXd>& y, const AarOptions& options) {
  AarRls rls(options);
  Eigen::MatrixXd out(options.order, y.size());
  for (Eigen::Index t = 0; t < y.size(); ++t) {
    rls.update(y(t));
    out.col(t) = rls.coefficients();
  }
  return out;
}

}  // namespace bcisim::dsp
