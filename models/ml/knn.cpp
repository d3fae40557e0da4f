#include "models/ml/knn.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "models/ml/json_matrix.hpp"

namespace bcisim::ml {

void Knn::fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) {
  if (params_.k < 1) throw std::invalid_argument("Knn: k must be >= 1");
  if (x.rows() < params_.k) throw std::invalid_argument("Knn: fewer training samples than k");
  train_x_ = x;
  train_class_ = class_index;
}

Eigen::MatrixXd Knn::vote_fractions(const Eigen::MatrixXd& x) const {
  check_predict_input(x);
  const int k = n_classes();
  const Eigen::Index n_train = train_x_.rows();
  const auto kk = static_cast<std::size_t>(params_.k);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(x.rows(), k);
  std::vector<std::pair<double, Eigen::Index>> dist(static_cast<std::size_t>(n_train));
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index t = 0; t < n_train; ++t) {
      dist[static_cast<std::size_t>(t)] = {(train_x_.row(t) - x.row(i)).squaredNorm(), t};
    }
    // (distance, training index) is a strict total order: the tie rule of the header.
    std::partial_sort(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(kk), dist.end());
    for (std::size_t m = 0; m < kk; ++m) {
      out(i, train_class_[static_cast<std::size_t>(dist[m].second)]) += 1.0;
    }
  }
  return out / static_cast<double>(params_.k);
}

Eigen::MatrixXd Knn::decision_encoded(const Eigen::MatrixXd& x) const {
  const Eigen::MatrixXd f = vote_fractions(x);
  if (n_classes() == 2) return f.col(1) - f.col(0);
  return f;
}

nlohmann::json Knn::params_json() const { return {{"k", params_.k}}; }

void Knn::load_params_json(const nlohmann::json& j) { params_.k = j.at("k").get<int>(); }

nlohmann::json Knn::model_json() const {
  return {{"train_x", matrix_to_json(train_x_)}, {"train_class", train_class_}};
}

void Knn::load_model_json(const nlohmann::json& j) {
  train_x_ = matrix_from_json(j.at("train_x"));
  train_class_ = j.at("train_class").get<std::vector<int>>();
  if (train_x_.cols() != n_features() ||
      train_x_.rows() != static_cast<Eigen::Index>(train_class_.size()) ||
      train_x_.rows() < params_.k) {
    throw std::invalid_argument("Knn: saved model does not fit n_features/k");
  }
  for (int c : train_class_) {
    if (c < 0 || c >= n_classes()) throw std::invalid_argument("Knn: bad saved class index");
  }
}

}  // namespace bcisim::ml
