#include "models/ml/standard_scaler.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "models/ml/json_matrix.hpp"

namespace bcisim::ml {

void StandardScaler::fit(const Eigen::MatrixXd& x) {
  if (x.rows() == 0 || x.cols() == 0) throw std::invalid_argument("StandardScaler: empty data");
  mean_ = x.colwise().mean().transpose();
  scale_.resize(x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double var = (x.col(c).array() - mean_(c)).square().mean();
    const double sd = std::sqrt(var);
    // sklearn treats scales below 10 * eps as zero (_handle_zeros_in_scale).
    scale_(c) = sd < 10.0 * std::numeric_limits<double>::epsilon() ? 1.0 : sd;
  }
}

Eigen::MatrixXd StandardScaler::transform(const Eigen::MatrixXd& x) const {
  if (!fitted()) throw std::logic_error("StandardScaler: transform before fit");
  if (x.cols() != mean_.size()) throw std::invalid_argument("StandardScaler: wrong width");
  return (x.rowwise() - mean_.transpose()).array().rowwise() / scale_.transpose().array();
}

Eigen::MatrixXd StandardScaler::fit_transform(const Eigen::MatrixXd& x) {
  fit(x);
  return transform(x);
}

Eigen::MatrixXd StandardScaler::inverse_transform(const Eigen::MatrixXd& z) const {
  if (!fitted()) throw std::logic_error("StandardScaler: inverse_transform before fit");
  if (z.cols() != mean_.size()) throw std::invalid_argument("StandardScaler: wrong width");
  Eigen::MatrixXd x = z.array().rowwise() * scale_.transpose().array();
  return x.rowwise() + mean_.transpose();
}

nlohmann::json StandardScaler::to_json() const {
  return {{"mean", vector_to_json(mean_)}, {"scale", vector_to_json(scale_)}};
}

StandardScaler StandardScaler::from_json(const nlohmann::json& j) {
  StandardScaler s;
  s.mean_ = vector_from_json(j.at("mean"));
  s.scale_ = vector_from_json(j.at("scale"));
  if (s.mean_.size() != s.scale_.size()) {
    throw std::invalid_argument("StandardScaler: 'mean' and 'scale' differ in length");
  }
  return s;
}

}  // namespace bcisim::ml
