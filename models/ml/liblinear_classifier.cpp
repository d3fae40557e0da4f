#include "models/ml/liblinear_classifier.hpp"

#include <linear.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "models/ml/json_matrix.hpp"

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

void LiblinearClassifier::fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) {
  const int k = n_classes();
  const int d = static_cast<int>(x.cols());
  const bool fit_intercept = params_.fit_intercept;
  std::vector<double> labels(class_index.begin(), class_index.end());
  LiblinearProblem p(x, labels, fit_intercept);

  parameter param{};
  param.solver_type = loss_ == LiblinearLoss::kLogistic ? L2R_LR : L2R_L2LOSS_SVC;
  param.eps = params_.tolerance;
  param.C = params_.c;
  param.nr_weight = 0;
  param.weight_label = nullptr;
  param.weight = nullptr;
  param.p = 0.1;
  param.init_sol = nullptr;
  if (const char* err = check_parameter(&p.prob, &param)) {
    throw std::invalid_argument(name() + ": liblinear: " + err);
  }
  set_print_string_function(&quiet);
  const LiblinearModel m(train(&p.prob, &param));
  if (!m) throw std::runtime_error(name() + ": liblinear train() failed");

  // liblinear orders classes by first appearance; map its columns back to our class indices.
  // Weight layout: w[feature * nr_w + column], nr_w = 1 for two classes (positive = label[0]).
  const int nr_w = (m->nr_class == 2) ? 1 : m->nr_class;
  const int n_rows = (k == 2) ? 1 : k;
  weights_ = Eigen::MatrixXd::Zero(n_rows, d);
  intercepts_ = Eigen::VectorXd::Zero(n_rows);
  for (int col = 0; col < nr_w; ++col) {
    int row = 0;
    double sign = 1.0;
    if (k == 2) {
      sign = (m->label[0] == 1) ? 1.0 : -1.0;  // our score is for class index 1
    } else {
      row = m->label[col];
    }
    for (int f = 0; f < d; ++f) weights_(row, f) = sign * m->w[f * nr_w + col];
    if (fit_intercept) intercepts_(row) = sign * m->w[d * nr_w + col] * m->bias;
  }
}

Eigen::MatrixXd LiblinearClassifier::decision_encoded(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd scores = x * weights_.transpose();
  scores.rowwise() += intercepts_.transpose();
  return scores;
}

nlohmann::json LiblinearClassifier::params_json() const {
  return {{"c", params_.c}, {"tolerance", params_.tolerance}, {"fit_intercept", params_.fit_intercept}};
}

void LiblinearClassifier::load_params_json(const nlohmann::json& j) {
  params_.c = j.at("c").get<double>();
  params_.tolerance = j.at("tolerance").get<double>();
  params_.fit_intercept = j.at("fit_intercept").get<bool>();
}

nlohmann::json LiblinearClassifier::model_json() const {
  return {{"weights", matrix_to_json(weights_)}, {"intercepts", vector_to_json(intercepts_)}};
}

void LiblinearClassifier::load_model_json(const nlohmann::json& j) {
  weights_ = matrix_from_json(j.at("weights"));
  intercepts_ = vector_from_json(j.at("intercepts"));
  const Eigen::Index rows = n_classes() == 2 ? 1 : n_classes();
  if (weights_.rows() != rows || weights_.cols() != n_features() || intercepts_.size() != rows) {
    throw std::invalid_argument(name() + ": saved weights do not fit classes/n_features");
  }
}

}  // namespace bcisim::ml
