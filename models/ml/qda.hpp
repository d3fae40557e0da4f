#pragma once
// Quadratic discriminant analysis (sklearn QuadraticDiscriminantAnalysis): per class the SVD of
// the centred samples, Xc = U S V', gives rotations V and variances S^2 / (n_k - 1), regularised
// as (1 - reg_param) S^2/(n_k - 1) + reg_param; the per-class score is the log posterior up to a
// constant, -0.5 (|(x - mu_k) V S^-1/2|^2 + sum log S2) + log prior_k (sklearn's
// _decision_function). Two classes: score = score_1 - score_0. Each class needs >= 2 samples.
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

struct QdaParams {
  double reg_param = 0.0;
};

class Qda final : public Classifier {
 public:
  static constexpr const char* kName = "qda";
  explicit Qda(QdaParams params = {}) : params_(params) {}
  std::string name() const override { return kName; }
  const QdaParams& params() const { return params_; }
  // Per-class log-posterior scores (n x K), also for two classes.
  Eigen::MatrixXd class_scores(const Eigen::MatrixXd& x) const;

 protected:
  void fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) override;
  Eigen::MatrixXd decision_encoded(const Eigen::MatrixXd& x) const override;
  nlohmann::json params_json() const override;
  void load_params_json(const nlohmann::json& j) override;
  nlohmann::json model_json() const override;
  void load_model_json(const nlohmann::json& j) override;

 private:
  QdaParams params_;
  Eigen::MatrixXd means_;                 // K x d
  std::vector<Eigen::MatrixXd> rotations_;  // d x r_k
  std::vector<Eigen::VectorXd> scalings_;   // r_k
  Eigen::VectorXd log_priors_;
};

}  // namespace bcisim::ml
