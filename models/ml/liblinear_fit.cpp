#include "models/ml/liblinear_fit.hpp"

#include <linear.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace bcisim::ml {
namespace {

// RAII for liblinear's model (allocated by train(), released by free_and_destroy_model()).
struct LiblinearModelDeleter {
  void operator()(model* m) const { free_and_destroy_model(&m); }
};
using LiblinearModel = std::unique_ptr<model, LiblinearModelDeleter>;

void quiet(const char*) {}

// liblinear's problem: dense rows as feature_node arrays (1-based indices, bias node, -1 end).
// The vectors own the storage; problem only points into them and lives no longer.
struct LiblinearProblem {
  std::vector<feature_node> nodes;
  std::vector<feature_node*> rows;
  std::vector<double> y;
  problem prob{};

  LiblinearProblem(const Eigen::MatrixXd& x, const std::vector<double>& labels, bool bias) {
    const auto n = static_cast<std::size_t>(x.rows());
    const int d = static_cast<int>(x.cols());
    const std::size_t width = static_cast<std::size_t>(d) + (bias ? 2 : 1);
    nodes.resize(n * width);
    rows.resize(n);
    y = labels;
    for (std::size_t i = 0; i < n; ++i) {
      feature_node* row = &nodes[i * width];
      rows[i] = row;
      for (int f = 0; f < d; ++f) row[f] = {f + 1, x(static_cast<Eigen::Index>(i), f)};
      if (bias) row[d] = {d + 1, 1.0};
      row[width - 1] = {-1, 0.0};
    }
    prob.l = static_cast<int>(n);
    prob.n = d + (bias ? 1 : 0);
    prob.y = y.data();
    prob.x = rows.data();
    prob.bias = bias ? 1.0 : -1.0;
  }
};

}  // namespace

void fit_liblinear(const Eigen::MatrixXd& x, const std::vector<int>& class_index, int n_classes, LiblinearLoss loss, double c,
                   double tolerance, bool fit_intercept, Eigen::MatrixXd& weights, Eigen::VectorXd& intercepts) {
  const int k = n_classes;
  const int d = static_cast<int>(x.cols());
  std::vector<double> labels(class_index.begin(), class_index.end());
  LiblinearProblem p(x, labels, fit_intercept);

  parameter param{};
  param.solver_type = loss == LiblinearLoss::kLogistic ? L2R_LR : L2R_L2LOSS_SVC;
  param.eps = tolerance;
  param.C = c;
  param.nr_weight = 0;
  param.weight_label = nullptr;
  param.weight = nullptr;
  param.p = 0.1;
  param.init_sol = nullptr;
  if (const char* err = check_parameter(&p.prob, &param)) {
    throw std::invalid_argument(std::string("liblinear: ") + err);
  }
  set_print_string_function(&quiet);
  const LiblinearModel m(train(&p.prob, &param));
  if (!m) throw std::runtime_error("liblinear train() failed");

  // liblinear orders classes by first appearance; map its columns back to our class indices.
  // Weight layout: w[feature * nr_w + column], nr_w = 1 for two classes (positive = label[0]).
  const int nr_w = (m->nr_class == 2) ? 1 : m->nr_class;
  const int n_rows = (k == 2) ? 1 : k;
  weights = Eigen::MatrixXd::Zero(n_rows, d);
  intercepts = Eigen::VectorXd::Zero(n_rows);
  for (int col = 0; col < nr_w; ++col) {
    int row = 0;
    double sign = 1.0;
    if (k == 2) {
      sign = (m->label[0] == 1) ? 1.0 : -1.0;  // our score is for class index 1
    } else {
      row = m->label[col];
    }
    for (int f = 0; f < d; ++f) weights(row, f) = sign * m->w[f * nr_w + col];
    if (fit_intercept) intercepts(row) = sign * m->w[d * nr_w + col] * m->bias;
  }
}

}  // namespace bcisim::ml
