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
// numbers (liblinear_classifier.hpp). The optimum is unique, so predictions agree with LinearSVC
// up to the solvers' tolerances (tests/oracle/test_ml_oracle.py reports the agreement). No global
// RNG is seeded.
#include "models/ml/liblinear_classifier.hpp"

namespace bcisim::ml {

using LinearSvmParams = LiblinearParams;

class LinearSvm final : public LiblinearClassifier {
 public:
  static constexpr const char* kName = "linear_svm";
  explicit LinearSvm(LinearSvmParams params = {}) : LiblinearClassifier(LiblinearLoss::kSquaredHinge, params) {}
  std::string name() const override { return kName; }
};

}  // namespace bcisim::ml
