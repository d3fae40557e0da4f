#pragma once
// The liblinear-trained linear classifiers of bcisim_ml (internal base of LinearSvm and
// LogisticRegression): the L2-regularised primal problem
//   min_w 0.5 |w|^2 + C sum_i loss(y_i w.[x_i, 1]),  one-vs-rest for K > 2 classes,
// solved by liblinear's trust-region Newton method (TRON), which draws no random numbers
// (liblinear's dual coordinate-descent solvers permute with the C library's global rand()). The
// bias is a constant feature 1 whose weight is regularised like the others (liblinear's and
// sklearn's liblinear solver's intercept_scaling = 1). Scores are x.w + b. After training the
// weights are copied out of liblinear's model (freed at once through RAII).
#include <string>

#include "models/ml/classifier.hpp"

namespace bcisim::ml {

enum class LiblinearLoss {
  kSquaredHinge,  // L2R_L2LOSS_SVC: max(0, 1 - y w.x)^2 (sklearn LinearSVC)
  kLogistic,      // L2R_LR: log(1 + exp(-y w.x)) (sklearn LogisticRegression(solver='liblinear'))
};

struct LiblinearParams {
  double c = 1.0;
  // TRON's stopping tolerance on the relative gradient norm; tighter than liblinear's default
  // 0.01 so that the solution is close to sklearn's (tol 1e-4).
  double tolerance = 1e-6;
  bool fit_intercept = true;
};

class LiblinearClassifier : public Classifier {
 public:
  const LiblinearParams& params() const { return params_; }
  // Rows: one weight vector per score column (1 x d for two classes, K x d otherwise).
  const Eigen::MatrixXd& weights() const { return weights_; }
  const Eigen::VectorXd& intercepts() const { return intercepts_; }

 protected:
  LiblinearClassifier(LiblinearLoss loss, LiblinearParams params) : loss_(loss), params_(params) {}
  void fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) override;
  Eigen::MatrixXd decision_encoded(const Eigen::MatrixXd& x) const override;
  nlohmann::json params_json() const override;
  void load_params_json(const nlohmann::json& j) override;
  nlohmann::json model_json() const override;
  void load_model_json(const nlohmann::json& j) override;

 private:
  LiblinearLoss loss_;
  LiblinearParams params_;
  Eigen::MatrixXd weights_;
  Eigen::VectorXd intercepts_;
};

}  // namespace bcisim::ml
