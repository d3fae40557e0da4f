#pragma once
// L2-regularised logistic regression trained by liblinear (liblinear_classifier.hpp, solver
// L2R_LR): sklearn.linear_model.LogisticRegression(solver='liblinear', C=1) - one-vs-rest for
// K > 2 classes, the intercept a constant feature 1 regularised like the other weights
// (intercept_scaling 1). The classifier of the Riemannian tangent space in Barachant et al. 2013
// and in MOABB's "TS + LR" pipelines. Scores are the linear decision values x.w + b (sklearn's
// decision_function); the tolerance is tighter than sklearn's 1e-4 so that the two solvers'
// optima agree closely (tests/oracle).
#include "models/ml/liblinear_classifier.hpp"

namespace bcisim::ml {

using LogisticRegressionParams = LiblinearParams;

class LogisticRegression final : public LiblinearClassifier {
 public:
  static constexpr const char* kName = "logistic_regression";
  explicit LogisticRegression(LogisticRegressionParams params = {}) : LiblinearClassifier(LiblinearLoss::kLogistic, params) {}
  std::string name() const override { return kName; }
};

}  // namespace bcisim::ml
