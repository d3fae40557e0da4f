#pragma once
// Z-score standardisation (sklearn.preprocessing.StandardScaler): per-feature mean and population
// standard deviation (ddof = 0) of the training data; a constant feature gets scale 1 so that it
// maps to 0 instead of dividing by zero (sklearn's _handle_zeros_in_scale). SVMs, kNN and the MLP
// need features on comparable scales.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace bcisim::ml {

class StandardScaler {
 public:
  void fit(const Eigen::MatrixXd& x);
  Eigen::MatrixXd transform(const Eigen::MatrixXd& x) const;
  Eigen::MatrixXd fit_transform(const Eigen::MatrixXd& x);
  Eigen::MatrixXd inverse_transform(const Eigen::MatrixXd& z) const;

  bool fitted() const { return mean_.size() > 0; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& scale() const { return scale_; }

  nlohmann::json to_json() const;
  static StandardScaler from_json(const nlohmann::json& j);

 private:
  Eigen::VectorXd mean_;
  Eigen::VectorXd scale_;
};

}  // namespace bcisim::ml
