#pragma once
// Kernel SVM trained by libsvm's C-SVC (sklearn.svm.SVC: C = 1, tol 1e-3, shrinking, cache 200 MB;
// sklearn ships a patched copy of the same libsvm). Kernels: linear (SVC(kernel='linear')) and
// RBF exp(-gamma |x - x'|^2) with gamma 'scale' = 1 / (d * X.var()) over all entries of the
// training matrix (1 if that variance is 0), as SVC(gamma='scale').
//
// Matching sklearn: sklearn's libsvm orders classes by sorted label; Debian's libsvm 3.24 orders
// them by first appearance. We hand libsvm the samples stably sorted by class, so both see the
// same class order and, since libsvm groups samples by class internally anyway, the same order of
// samples. Binary score: libsvm's decision value is positive for its first class; like sklearn we
// negate it so that a positive score means classes()[1]. K > 2: one-vs-one, predict() by libsvm's
// voting (a tie goes to the lowest class), decision_function() as sklearn's
// decision_function_shape='ovr' (votes plus transformed confidences, sklearn's
// _ovr_decision_function).
//
// Determinism: libsvm calls rand() only for probability estimates (probability = 1) and in
// svm_cross_validation; neither is used, no global RNG is seeded. The support vectors, dual
// coefficients and offsets are copied out of libsvm's model (freed at once through RAII) and
// the decision values are evaluated here, with the formula of svm_predict_values().
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

enum class SvcKernel { kLinear, kRbf };

struct SvcParams {
  SvcKernel kernel = SvcKernel::kRbf;
  double c = 1.0;
  // gamma <= 0 selects sklearn's 'scale'; the value used is gamma_used() after fit.
  double gamma = 0.0;
  double tolerance = 1e-3;
  double cache_size_mb = 200.0;
  bool shrinking = true;
};

class Svc final : public Classifier {
 public:
  static constexpr const char* kName = "svc";
  explicit Svc(SvcParams params = {}) : params_(params) {}
  std::string name() const override { return kName; }
  Labels predict(const Eigen::MatrixXd& x) const override;

  const SvcParams& params() const { return params_; }
  double gamma_used() const { return gamma_used_; }
  Eigen::Index n_support_vectors() const { return support_vectors_.rows(); }
  // One-vs-one decision values (n x K(K-1)/2), pairs (0,1), (0,2), ..., (1,2), ...; positive
  // means the first class of the pair (libsvm's convention).
  Eigen::MatrixXd ovo_decision(const Eigen::MatrixXd& x) const;

 protected:
  void fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) override;
  Eigen::MatrixXd decision_encoded(const Eigen::MatrixXd& x) const override;
  nlohmann::json params_json() const override;
  void load_params_json(const nlohmann::json& j) override;
  nlohmann::json model_json() const override;
  void load_model_json(const nlohmann::json& j) override;

 private:
  Eigen::VectorXd kernel_row(const Eigen::VectorXd& sample) const;

  SvcParams params_;
  double gamma_used_ = 0.0;
  Eigen::MatrixXd support_vectors_;  // l x d, grouped by class
  Eigen::MatrixXd dual_coef_;        // (K - 1) x l, libsvm's sv_coef
  Eigen::VectorXd rho_;              // K(K-1)/2 offsets
  std::vector<int> n_sv_;            // support vectors per class
};

}  // namespace bcisim::ml
