#pragma once
// The liblinear training shared by LinearSvm and LogisticRegression (internal to bcisim_ml): the
// L2-regularised primal problem
//   min_w 0.5 |w|^2 + C sum_i loss(y_i w.[x_i, 1]),  one-vs-rest for K > 2 classes,
// solved by liblinear's trust-region Newton method (TRON), which draws no random numbers
// (liblinear's dual coordinate-descent solvers permute with the C library's global rand()). The
// bias is a constant feature 1 whose weight is regularised like the others (liblinear's and
// sklearn's liblinear solver's intercept_scaling = 1).
#include <vector>

#include <Eigen/Dense>

namespace bcisim::ml {

enum class LiblinearLoss {
  kSquaredHinge,  // L2R_L2LOSS_SVC: max(0, 1 - y w.x)^2 (sklearn LinearSVC)
  kLogistic,      // L2R_LR: log(1 + exp(-y w.x)) (sklearn LogisticRegression(solver='liblinear'))
};

// Rows of `weights` (and entries of `intercepts`): one per score column, 1 for two classes (the
// score of class index 1), n_classes otherwise. Throws std::invalid_argument when liblinear refuses
// the parameters, std::runtime_error when it fails.
void fit_liblinear(const Eigen::MatrixXd& x, const std::vector<int>& class_index, int n_classes, LiblinearLoss loss, double c,
                   double tolerance, bool fit_intercept, Eigen::MatrixXd& weights, Eigen::VectorXd& intercepts);

}  // namespace bcisim::ml
