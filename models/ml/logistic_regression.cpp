#include "models/ml/logistic_regression.hpp"

#include <stdexcept>
#include <string>

#include "models/ml/json_matrix.hpp"
#include "models/ml/liblinear_fit.hpp"

namespace bcisim::ml {

void LogisticRegression::fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) {
  try {
    fit_liblinear(x, class_index, n_classes(), LiblinearLoss::kLogistic, params_.c, params_.tolerance, params_.fit_intercept, weights_,
                  intercepts_);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("LogisticRegression: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("LogisticRegression: ") + e.what());
  }
}

Eigen::MatrixXd LogisticRegression::decision_encoded(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd scores = x * weights_.transpose();
  scores.rowwise() += intercepts_.transpose();
  return scores;
}

nlohmann::json LogisticRegression::params_json() const {
  return {{"c", params_.c}, {"tolerance", params_.tolerance}, {"fit_intercept", params_.fit_intercept}};
}

void LogisticRegression::load_params_json(const nlohmann::json& j) {
  params_.c = j.at("c").get<double>();
  params_.tolerance = j.at("tolerance").get<double>();
  params_.fit_intercept = j.at("fit_intercept").get<bool>();
}

nlohmann::json LogisticRegression::model_json() const {
  return {{"weights", matrix_to_json(weights_)}, {"intercepts", vector_to_json(intercepts_)}};
}

void LogisticRegression::load_model_json(const nlohmann::json& j) {
  weights_ = matrix_from_json(j.at("weights"));
  intercepts_ = vector_from_json(j.at("intercepts"));
  const Eigen::Index rows = n_classes() == 2 ? 1 : n_classes();
  if (weights_.rows() != rows || weights_.cols() != n_features() || intercepts_.size() != rows) {
    throw std::invalid_argument("LogisticRegression: saved weights do not fit classes/n_features");
  }
}

}  // namespace bcisim::ml
