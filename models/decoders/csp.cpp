#include "models/decoders/csp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "models/ml/json_matrix.hpp"

namespace bcisim::decoders {

namespace {

template <typename Matrix>
Matrix concatenated_covariance_impl(const std::vector<Matrix>& epochs) {
  if (epochs.empty()) throw std::invalid_argument("concatenated_covariance: no epochs");
  const Eigen::Index p = epochs.front().rows();
  double n = 0.0;
  Matrix c = Matrix::Zero(p, p);
  for (const auto& e : epochs) {
    if (e.rows() != p) throw std::invalid_argument("concatenated_covariance: epochs differ in channel count");
    c += e * e.adjoint();
    n += static_cast<double>(e.cols());
  }
  if (n < 2.0) throw std::invalid_argument("concatenated_covariance: fewer than two samples");
  return c / (n - 1.0);
}

template <typename Matrix>
Matrix shrink(const Matrix& c, double s) {
  if (s <= 0.0) return c;
  const double mu = std::real(c.trace()) / static_cast<double>(c.rows());
  Matrix out = (1.0 - s) * c;
  out.diagonal().array() += s * mu;
  return out;
}

// Eq. (9) needs C_a + C_b positive definite. A flat or duplicated channel (or fewer samples than
// channels) makes it singular, and the generalized eigenproblem then gives filters of arbitrary
// size or NaN, which would flow into the classifier unnoticed (mne's eigh raises there). The
// ratio of the extreme eigenvalues says it: sound band-passed EEG stays many orders above the
// bound; exactly dependent channels fall to round-off (~1e-16).
constexpr double kSingularRatio = 1e-10;

template <typename Matrix>
void require_positive_definite(const Matrix& sum, const char* who) {
  if (!sum.allFinite())
    throw std::invalid_argument(std::string(who) + ": C_a + C_b is not finite (a NaN or an infinity in the calibration epochs)");
  const Eigen::SelfAdjointEigenSolver<Matrix> es(sum, Eigen::EigenvaluesOnly);
  const double smallest = es.eigenvalues().minCoeff(), largest = es.eigenvalues().maxCoeff();
  if (es.info() == Eigen::Success && largest > 0.0 && smallest > kSingularRatio * largest) return;
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3g", largest > 0.0 ? smallest / largest : 0.0);
  throw std::invalid_argument(std::string(who) + ": C_a + C_b is singular (smallest / largest eigenvalue " + ratio +
                              ", below 1e-10): a flat or duplicated channel, or fewer samples than channels; CSP shrinkage > 0 "
                              "would regularise it");
}

// Column indices of the kept eigenvectors, eigenvalues ascending: the m largest (largest first),
// then the m smallest (smallest first).
std::vector<Eigen::Index> kept_order(Eigen::Index p, int pairs) {
  if (pairs < 1 || 2 * pairs > p)
    throw std::invalid_argument("csp: pairs must be in [1, channels / 2], got " + std::to_string(pairs));
  std::vector<Eigen::Index> order;
  for (int i = 0; i < pairs; ++i) order.push_back(p - 1 - i);
  for (int i = 0; i < pairs; ++i) order.push_back(i);
  return order;
}

}  // namespace

Eigen::MatrixXd concatenated_covariance(const std::vector<Eigen::MatrixXd>& epochs) {
  return concatenated_covariance_impl(epochs);
}

Eigen::MatrixXcd concatenated_covariance(const std::vector<Eigen::MatrixXcd>& epochs) {
  return concatenated_covariance_impl(epochs);
}

void Csp::fit(const std::vector<Eigen::MatrixXd>& class_a, const std::vector<Eigen::MatrixXd>& class_b, int pairs,
              double shrinkage) {
  const Eigen::MatrixXd ca = shrink(concatenated_covariance(class_a), shrinkage);
  const Eigen::MatrixXd cb = shrink(concatenated_covariance(class_b), shrinkage);
  require_positive_definite<Eigen::MatrixXd>(ca + cb, "csp");
  // eq. (9) by GEVD: C_a w = lambda (C_a + C_b) w, eigenvalues ascending, w^T (C_a + C_b) w = 1.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(ca, ca + cb, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (ges.info() != Eigen::Success) throw std::runtime_error("csp: generalized eigenproblem failed");
  const auto order = kept_order(ca.rows(), pairs);
  filters_.resize(static_cast<Eigen::Index>(order.size()), ca.rows());
  eigenvalues_.resize(static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    Eigen::VectorXd w = ges.eigenvectors().col(order[k]);
    // Deterministic sign: largest-magnitude weight positive (features do not depend on it).
    Eigen::Index imax = 0;
    w.cwiseAbs().maxCoeff(&imax);
    if (w(imax) < 0.0) w = -w;
    filters_.row(static_cast<Eigen::Index>(k)) = w.transpose();
    eigenvalues_(static_cast<Eigen::Index>(k)) = ges.eigenvalues()(order[k]);
  }
}

Eigen::VectorXd Csp::features(const Eigen::MatrixXd& epoch) const {
  if (!fitted()) throw std::logic_error("csp: not fitted");
  if (epoch.rows() != filters_.cols()) throw std::invalid_argument("csp: epoch has the wrong channel count");
  const Eigen::MatrixXd z = filters_ * epoch;
  return (z.array().square().rowwise().mean()).log().matrix();
}

nlohmann::json Csp::to_json() const {
  return {{"filters", ml::matrix_to_json(filters_)}, {"eigenvalues", ml::vector_to_json(eigenvalues_)}};
}

void Csp::load_json(const nlohmann::json& j) {
  filters_ = ml::matrix_from_json(j.at("filters"));
  eigenvalues_ = ml::vector_from_json(j.at("eigenvalues"));
}

void ComplexCsp::fit(const std::vector<Eigen::MatrixXcd>& class_a, const std::vector<Eigen::MatrixXcd>& class_b,
                     int pairs, double shrinkage) {
  const Eigen::MatrixXcd ca = shrink(concatenated_covariance(class_a), shrinkage);
  const Eigen::MatrixXcd cb = shrink(concatenated_covariance(class_b), shrinkage);
  require_positive_definite<Eigen::MatrixXcd>(ca + cb, "mpcsp");
  // Appendix A, eq. (24): C*_a w = lambda (C*_a + C*_b) w by Cholesky whitening.
  const Eigen::LLT<Eigen::MatrixXcd> llt(ca + cb);
  if (llt.info() != Eigen::Success) throw std::runtime_error("mpcsp: C*_a + C*_b is not positive definite");
  const Eigen::MatrixXcd l = llt.matrixL();
  const Eigen::MatrixXcd linv = l.triangularView<Eigen::Lower>().solve(Eigen::MatrixXcd::Identity(ca.rows(), ca.rows()));
  Eigen::MatrixXcd m = linv * ca * linv.adjoint();
  m = 0.5 * (m + m.adjoint()).eval();  // exactly Hermitian
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(m);
  if (es.info() != Eigen::Success) throw std::runtime_error("mpcsp: eigenproblem failed");
  const auto order = kept_order(ca.rows(), pairs);
  filters_.resize(static_cast<Eigen::Index>(order.size()), ca.rows());
  eigenvalues_.resize(static_cast<Eigen::Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) {
    Eigen::VectorXcd w = linv.adjoint() * es.eigenvectors().col(order[k]);
    // Deterministic phase: largest-magnitude weight real and positive.
    Eigen::Index imax = 0;
    w.cwiseAbs().maxCoeff(&imax);
    w *= std::conj(w(imax)) / std::abs(w(imax));
    filters_.row(static_cast<Eigen::Index>(k)) = w.adjoint();
    eigenvalues_(static_cast<Eigen::Index>(k)) = es.eigenvalues()(order[k]);
  }
}

Eigen::VectorXd ComplexCsp::features(const Eigen::MatrixXcd& analytic_epoch) const {
  if (!fitted()) throw std::logic_error("mpcsp: not fitted");
  if (analytic_epoch.rows() != filters_.cols()) throw std::invalid_argument("mpcsp: epoch has the wrong channel count");
  const Eigen::MatrixXcd z = filters_ * analytic_epoch;
  return (z.array().abs2().rowwise().mean()).log().matrix();
}

nlohmann::json ComplexCsp::to_json() const {
  return {{"filters_re", ml::matrix_to_json(filters_.real())},
          {"filters_im", ml::matrix_to_json(filters_.imag())},
          {"eigenvalues", ml::vector_to_json(eigenvalues_)}};
}

void ComplexCsp::load_json(const nlohmann::json& j) {
  const Eigen::MatrixXd re = ml::matrix_from_json(j.at("filters_re"));
  const Eigen::MatrixXd im = ml::matrix_from_json(j.at("filters_im"));
  filters_.resize(re.rows(), re.cols());
  filters_.real() = re;
  filters_.imag() = im;
  eigenvalues_ = ml::vector_from_json(j.at("eigenvalues"));
}

double parzen_mutual_information(const Eigen::VectorXd& feature, const std::vector<int>& labels) {
  const Eigen::Index n = feature.size();
  if (n != static_cast<Eigen::Index>(labels.size()) || n < 2) throw std::invalid_argument("mibif: size mismatch");
  std::vector<int> classes(labels);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  const double mean = feature.mean();
  const double sd = std::sqrt((feature.array() - mean).square().sum() / static_cast<double>(n - 1));
  if (!(sd > 0.0)) return 0.0;
  const double h = std::pow(4.0 / (3.0 * static_cast<double>(n)), 0.2) * sd;
  std::vector<double> prior(classes.size(), 0.0);
  std::vector<int> idx(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto it = std::lower_bound(classes.begin(), classes.end(), labels[static_cast<std::size_t>(i)]);
    idx[static_cast<std::size_t>(i)] = static_cast<int>(it - classes.begin());
    prior[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])] += 1.0;
  }
  double h_w = 0.0;
  for (double& p : prior) {
    p /= static_cast<double>(n);
    if (p > 0.0) h_w -= p * std::log2(p);
  }
  // p(f_i | w) P(w) = (1/n) sum_{j in w} K((f_i - f_j) / h): the Parzen normalisations cancel in
  // p(w | f_i).
  double h_w_given_f = 0.0;
  std::vector<double> joint(classes.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    std::fill(joint.begin(), joint.end(), 0.0);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double u = (feature(i) - feature(j)) / h;
      joint[static_cast<std::size_t>(idx[static_cast<std::size_t>(j)])] += std::exp(-0.5 * u * u);
    }
    const double total = std::accumulate(joint.begin(), joint.end(), 0.0);
    for (double v : joint) {
      const double p = v / total;
      if (p > 0.0) h_w_given_f -= p * std::log2(p);
    }
  }
  h_w_given_f /= static_cast<double>(n);
  return h_w - h_w_given_f;
}

std::vector<int> mibif_select(const Eigen::MatrixXd& x, const std::vector<int>& labels, int k, int pairs) {
  const int d = static_cast<int>(x.cols());
  const int block = 2 * pairs;
  if (block <= 0 || d % block != 0) throw std::invalid_argument("mibif: columns are not blocks of 2 * pairs");
  std::vector<double> mi(static_cast<std::size_t>(d));
  for (int c = 0; c < d; ++c) mi[static_cast<std::size_t>(c)] = parzen_mutual_information(x.col(c), labels);
  std::vector<int> order(static_cast<std::size_t>(d));
  std::iota(order.begin(), order.end(), 0);
  // Stable: equal information keeps the lower index (deterministic).
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mi[static_cast<std::size_t>(a)] > mi[static_cast<std::size_t>(b)]; });
  std::vector<int> chosen;
  for (int r = 0; r < std::min(k, d); ++r) {
    const int c = order[static_cast<std::size_t>(r)];
    const int band = c / block;
    chosen.push_back(c);
    chosen.push_back(band * block + pair_partner(c % block, pairs));
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

}  // namespace bcisim::decoders
