#include "models/dsp/yule_walker.hpp"

#include <stdexcept>

namespace bcisim::dsp {

Eigen::VectorXd autocorrelation_biased(const Eigen::Ref<const Eigen::VectorXd>& x, int max_lag,
                                       bool demean) {
  const Eigen::Index n = x.size();
  if (max_lag < 0 || max_lag >= n) throw std::invalid_argument("autocorrelation: lag >= length");
  Eigen::VectorXd xc = x;
  if (demean) xc.array() -= xc.mean();
  Eigen::VectorXd r(max_lag + 1);
  for (int k = 0; k <= max_lag; ++k) {
    r(k) = xc.head(n - k).dot(xc.tail(n - k)) / static_cast<double>(n);
  }
  return r;
}

ArModel levinson_durbin(const Eigen::Ref<const Eigen::VectorXd>& r, int order) {
  if (order < 1 || r.size() < order + 1) {
    throw std::invalid_argument("levinson_durbin: need r(0..order), order >= 1");
  }
  if (!(r(0) > 0.0)) throw std::invalid_argument("levinson_durbin: r(0) must be positive");
  // a holds the prediction-error filter 1 + sum a(k) z^-k of the current order (eq. (3)).
  Eigen::VectorXd a = Eigen::VectorXd::Zero(order);
  Eigen::VectorXd prev(order);
  double err = r(0);
  for (int m = 1; m <= order; ++m) {
    double acc = r(m);
    for (int k = 1; k < m; ++k) acc += a(k - 1) * r(m - k);
    const double reflection = -acc / err;
    prev.head(m - 1) = a.head(m - 1);
    for (int k = 1; k < m; ++k) a(k - 1) = prev(k - 1) + reflection * prev(m - k - 1);
    a(m - 1) = reflection;
    err *= (1.0 - reflection * reflection);
    if (!(err > 0.0)) throw std::runtime_error("levinson_durbin: singular autocorrelation");
  }
  return {a, err};
}

ArModel yule_walker(const Eigen::Ref<const Eigen::VectorXd>& x, int order, bool demean) {
  return levinson_durbin(autocorrelation_biased(x, order, demean), order);
}

}  // namespace bcisim::dsp
