#pragma once
// L2-regularised logistic regression trained by liblinear (liblinear_fit.hpp, solver L2R_LR):
// sklearn.linear_model.LogisticRegression(solver='liblinear', C=1) - one-vs-rest for K > 2
// classes, the intercept a constant feature 1 regularised like the other weights
// (intercept_scaling 1). The classifier of the Riemannian tangent space in Barachant et al. 2013
// and in MOABB's "TS + LR" pipelines. Scores are the linear decision values x.w + b (sklearn's
// decision_function); the tolerance is tighter than sklearn's 1e-4 so that the two solvers'
// optima agree closely (tests/oracle).
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

struct LogisticRegressionParams {
  double c = 1.0;
  double tolerance = 1e-6;
  bool fit_intercept = true;
};

class LogisticRegression final : public Classifier {
 public:
  static constexpr const char* kName = "logistic_regression";
  explicit LogisticRegression(LogisticRegressionParams params = {}) : params_(params) {}
  std::string name() const override { return kName; }
  const LogisticRegressionParams& params() const { return params_; }
  const Eigen::MatrixXd& weights() const { return weights_; }
  const Eigen::VectorXd& intercepts() const { return intercepts_; }

 protected:
  void fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) override;
  Eigen::MatrixXd decision_encoded(const Eigen::MatrixXd& x) const override;
  nlohmann::json params_json() const override;
  void load_params_json(const nlohmann::json& j) override;
  nlohmann::json model_json() const override;
  void load_model_json(const nlohmann::json& j) override;

 private:
  LogisticRegressionParams params_;
  Eigen::MatrixXd weights_;
  Eigen::VectorXd intercepts_;
};

}  // namespace bcisim::ml
