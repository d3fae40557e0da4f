#pragma once
// Linear SVM trained by liblinear (sklearn.svm.LinearSVC with its defaults: L2 penalty, squared
// hinge loss, C = 1, one-vs-rest for K > 2 classes, intercept_scaling 1 with the bias weight
// regularised like every other weight).
//
// Solver. sklearn runs liblinear's dual coordinate descent (solver 1, L2R_L2LOSS_SVC_DUAL) with
// its own seeded generator; in Debian's liblinear 2.3 that solver permutes the coordinates with
// the C library's global rand(), which would make our results depend on whatever else called
// rand() in the process (DESIGN.md, "Randomness"). We solve the SAME
// strictly convex primal problem,  min_w 0.5 |w|^2 + C sum_i max(0, 1 - y_i w.[x_i, 1])^2,
// with liblinear's trust-region Newton solver (solver 2, L2R_L2LOSS_SVC), which draws no random
// numbers. The optimum is unique, so predictions agree with LinearSVC up to the solvers'
// tolerances (tests/oracle/test_ml_oracle.py reports the agreement). No global RNG is seeded.
//
// After training the weights are copied out of liblinear's model (freed at once through RAII);
// scores are computed here as x.w + b.
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

struct LinearSvmParams {
  double c = 1.0;
  // liblinear's TRON stopping tolerance on the relative gradient norm; tighter than liblinear's
  // default 0.01 so that the solution is close to sklearn's dual optimum (tol 1e-4).
  double tolerance = 1e-6;
  bool fit_intercept = true;
};

class LinearSvm final : public Classifier {
 public:
  static constexpr const char* kName = "linear_svm";
  explicit LinearSvm(LinearSvmParams params = {}) : params_(params) {}
  std::string name() const override { return kName; }
  const LinearSvmParams& params() const { return params_; }
  // Rows: one weight vector per score column (1 x d for two classes, K x d otherwise).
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
  LinearSvmParams params_;
  Eigen::MatrixXd weights_;
  Eigen::VectorXd intercepts_;
};

}  // namespace bcisim::ml
