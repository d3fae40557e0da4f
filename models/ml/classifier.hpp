#pragma once
// The common classifier interface of bcisim_ml.
//
// Conventions follow scikit-learn so that the oracle (tests/oracle/test_ml_oracle.py) can compare
// predictions and scores one to one:
//   * labels are any integers; classes() holds the distinct labels sorted ascending (sklearn's
//     classes_ after np.unique);
//   * decision_function() returns n x 1 for two classes: the signed score of the POSITIVE class,
//     which is classes()[1] (the larger label), positive meaning "classes()[1]"; and n x K for
//     K > 2 classes, one column per class in classes() order;
//   * predict() of the base class: for two classes score > 0 -> classes()[1], else classes()[0]
//     (sklearn's LinearClassifierMixin); for K classes the first maximum (np.argmax).
// Models are saved as JSON: {"name", "classes", "n_features", "params", "model"}. Doubles are
// written by nlohmann::json as the shortest decimal string that round-trips and read back with a
// correctly rounded strtod, so a reloaded model is bit-identical (tested in tests/ml).
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace bcisim::ml {

using Labels = std::vector<int>;

class Classifier {
 public:
  virtual ~Classifier() = default;

  // Short stable identifier, also the "name" key of the JSON model ("linear_svm", "svc", ...).
  virtual std::string name() const = 0;

  // x: n samples x d features; y: n labels with at least two distinct values. Refits from scratch.
  void fit(const Eigen::MatrixXd& x, const Labels& y);
  // n x 1 (two classes) or n x K scores, see the header comment.
  Eigen::MatrixXd decision_function(const Eigen::MatrixXd& x) const;
  virtual Labels predict(const Eigen::MatrixXd& x) const;
  // Convenience for one sample (a row or column vector of d values).
  int predict_one(const Eigen::VectorXd& sample) const;

  const Labels& classes() const { return classes_; }
  int n_classes() const { return static_cast<int>(classes_.size()); }
  int n_features() const { return n_features_; }
  bool fitted() const { return !classes_.empty(); }

  nlohmann::json to_json() const;
  // Replaces this classifier's parameters and model by the saved ones; throws
  // std::invalid_argument when the JSON was written by another classifier type.
  void load_json(const nlohmann::json& j);

 protected:
  // Called by fit() after the labels were encoded: class_index[i] in [0, n_classes()).
  virtual void fit_encoded(const Eigen::MatrixXd& x, const std::vector<int>& class_index) = 0;
  virtual Eigen::MatrixXd decision_encoded(const Eigen::MatrixXd& x) const = 0;
  virtual nlohmann::json params_json() const = 0;
  virtual void load_params_json(const nlohmann::json& j) = 0;
  virtual nlohmann::json model_json() const = 0;
  virtual void load_model_json(const nlohmann::json& j) = 0;

  // Throws std::logic_error if not fitted, std::invalid_argument if x has the wrong width.
  void check_predict_input(const Eigen::MatrixXd& x) const;
  // Maps per-class scores (n x K, K >= 2) to predictions with the base-class rule above.
  Labels labels_from_scores(const Eigen::MatrixXd& scores) const;

 private:
  Labels classes_;
  int n_features_ = 0;
};

// Sorted distinct labels of y (np.unique) and each sample's index into them.
struct EncodedLabels {
  Labels classes;
  std::vector<int> index;
};
EncodedLabels encode_labels(const Labels& y);

}  // namespace bcisim::ml
