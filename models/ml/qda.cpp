#include "models/ml/qda.hpp"

#include <cmath>
#include <stdexcept>

#include "models/ml/json_matrix.hpp"

namespace bcisim::ml {

void Qda::fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) {
  const int k = n_classes();
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  if (!(params_.reg_param >= 0.0 && params_.reg_param <= 1.0)) {
    throw std::invalid_argument("Qda: reg_param must lie in [0, 1]");
  }
  std::vector<Eigen::Index> counts(static_cast<std::size_t>(k), 0);
  for (int c : class_index) ++counts[static_cast<std::size_t>(c)];
  means_.resize(k, d);
  rotations_.assign(static_cast<std::size_t>(k), {});
  scalings_.assign(static_cast<std::size_t>(k), {});
  log_priors_.resize(k);
  for (int c = 0; c < k; ++c) {
    const Eigen::Index nc = counts[static_cast<std::size_t>(c)];
    if (nc < 2) throw std::invalid_argument("Qda: a class has fewer than 2 samples");
    Eigen::MatrixXd xg(nc, d);
    Eigen::Index r = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (class_index[static_cast<std::size_t>(i)] == c) xg.row(r++) = x.row(i);
    }
    means_.row(c) = xg.colwise().mean();
    const Eigen::MatrixXd xgc = xg.rowwise() - means_.row(c);
    Eigen::BDCSVD<Eigen::MatrixXd> svd(xgc, Eigen::ComputeThinV);
    Eigen::VectorXd s2 = svd.singularValues().array().square() / static_cast<double>(nc - 1);
    s2 = (1.0 - params_.reg_param) * s2.array() + params_.reg_param;
    rotations_[static_cast<std::size_t>(c)] = svd.matrixV();
    scalings_[static_cast<std::size_t>(c)] = s2;
    log_priors_(c) = std::log(static_cast<double>(nc) / static_cast<double>(n));
  }
}

Eigen::MatrixXd Qda::class_scores(const Eigen::MatrixXd& x) const {
  check_predict_input(x);
  const int k = n_classes();
  Eigen::MatrixXd out(x.rows(), k);
  for (int c = 0; c < k; ++c) {
    const auto& rot = rotations_[static_cast<std::size_t>(c)];
    const auto& s2 = scalings_[static_cast<std::size_t>(c)];
    // A zero variance (collinear class, reg_param 0) gives inf/NaN, as in sklearn.
    const Eigen::MatrixXd w = rot * s2.array().rsqrt().matrix().asDiagonal();
    const Eigen::MatrixXd z = (x.rowwise() - means_.row(c)) * w;
    const double u = s2.array().log().sum();
    out.col(c) = (-0.5 * (z.rowwise().squaredNorm().array() + u) + log_priors_(c)).matrix();
  }
  return out;
}

Eigen::MatrixXd Qda::decision_encoded(const Eigen::MatrixXd& x) const {
  const Eigen::MatrixXd s = class_scores(x);
  if (n_classes() == 2) return s.col(1) - s.col(0);
  return s;
}

nlohmann::json Qda::params_json() const { return {{"reg_param", params_.reg_param}}; }

void Qda::load_params_json(const nlohmann::json& j) {
  params_.reg_param = j.at("reg_param").get<double>();
}

nlohmann::json Qda::model_json() const {
  nlohmann::json rot = nlohmann::json::array();
  nlohmann::json sc = nlohmann::json::array();
  for (std::size_t c = 0; c < rotations_.size(); ++c) {
    rot.push_back(matrix_to_json(rotations_[c]));
    sc.push_back(vector_to_json(scalings_[c]));
  }
  return {{"means", matrix_to_json(means_)}, {"rotations", rot}, {"scalings", sc},
          {"log_priors", vector_to_json(log_priors_)}};
}

void Qda::load_model_json(const nlohmann::json& j) {
  means_ = matrix_from_json(j.at("means"));
  log_priors_ = vector_from_json(j.at("log_priors"));
  const auto k = static_cast<std::size_t>(n_classes());
  const auto& rot = j.at("rotations");
  const auto& sc = j.at("scalings");
  if (means_.rows() != n_classes() || means_.cols() != n_features() ||
      log_priors_.size() != n_classes() || rot.size() != k || sc.size() != k) {
    throw std::invalid_argument("Qda: saved model does not fit classes/n_features");
  }
  rotations_.clear();
  scalings_.clear();
  for (std::size_t c = 0; c < k; ++c) {
    rotations_.push_back(matrix_from_json(rot[c]));
    scalings_.push_back(vector_from_json(sc[c]));
    if (rotations_.back().rows() != n_features() ||
        rotations_.back().cols() != scalings_.back().size()) {
      throw std::invalid_argument("Qda: saved rotation/scaling sizes disagree");
    }
  }
}

}  // namespace bcisim::ml
