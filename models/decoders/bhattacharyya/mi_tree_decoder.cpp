#include "models/decoders/bhattacharyya/mi_tree_decoder.hpp"

#include <stdexcept>
#include <string>

#include "models/ml/classifier_factory.hpp"

namespace bcisim::decoders::bhattacharyya {
namespace {

// The score column of `label` in a classifier's decision_function row (binary: one column, the
// positive class classes()[1]).
double score_of(const ml::Classifier& c, const Eigen::MatrixXd& scores, int label) {
  const ml::Labels& classes = c.classes();
  if (scores.cols() == 1) return label == classes[1] ? scores(0, 0) : -scores(0, 0);
  for (std::size_t k = 0; k < classes.size(); ++k) {
    if (classes[k] == label) return scores(0, static_cast<Eigen::Index>(k));
  }
  return 0.0;
}

}  // namespace

MiTreeDecoder::MiTreeDecoder(MiTreeDecoderOptions options, ClassifierFactory make_node)
    : options_(std::move(options)), make_node_(std::move(make_node)), features_(options_.features) {
  if (!make_node_) throw std::invalid_argument("bhattacharyya MI tree: no node classifier factory");
  if (!(options_.window_s > 0)) throw std::invalid_argument("bhattacharyya MI tree: window_s must be > 0");
}

void MiTreeDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream&) {
  if (epochs.empty()) throw std::invalid_argument("bhattacharyya MI tree: no calibration epoch");
  const int d = features_.size(static_cast<int>(epochs.front().data.rows()));
  Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), d);
  ml::Labels labels(epochs.size());
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = features_.compute(epochs[i].data).transpose();
    labels[i] = epochs[i].label;
  }
  fit_features(x, labels);
}

void MiTreeDecoder::fit_features(const Eigen::MatrixXd& x, const ml::Labels& labels) {
  if (x.rows() == 0 || static_cast<std::size_t>(x.rows()) != labels.size()) {
    throw std::invalid_argument("bhattacharyya MI tree: " + std::to_string(x.rows()) + " feature rows for " + std::to_string(labels.size()) +
                                " labels");
  }
  const Eigen::Index d = x.cols();
  ml::Labels side(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] > 6) {
      throw std::invalid_argument("bhattacharyya MI tree: label " + std::to_string(labels[i]) + " outside 0..6");
    }
    side[i] = side_of(labels[i]);
  }
  auto scaled = [&](ml::StandardScaler& scaler, const Eigen::MatrixXd& m) {
    if (!options_.standardize_features) return m;
    return scaler.fit_transform(m);
  };
  side_ = make_node_();
  side_->fit(scaled(scaler_[0], x), side);
  for (int s = 1; s <= 2; ++s) {
    std::vector<int> rows;
    ml::Labels part;
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (side_of(labels[i]) != s) continue;
      rows.push_back(static_cast<int>(i));
      part.push_back(part_of(labels[i]));
    }
    Eigen::MatrixXd xs(static_cast<Eigen::Index>(rows.size()), d);
    for (std::size_t r = 0; r < rows.size(); ++r) xs.row(static_cast<Eigen::Index>(r)) = x.row(rows[r]);
    part_[s - 1] = make_node_();
    part_[s - 1]->fit(scaled(scaler_[s], xs), part);  // throws when a side has fewer than two parts
  }
}

Decision MiTreeDecoder::decide(const Eigen::VectorXd& f) const {
  if (!calibrated()) throw std::logic_error("bhattacharyya MI tree: decode before calibrate");
  auto input = [&](int node) -> Eigen::MatrixXd {
    if (!scaler_[node].fitted()) return f.transpose();
    return scaler_[node].transform(f.transpose());
  };
  const Eigen::MatrixXd row = input(0);
  const int side = side_->predict(row)[0];
  if (side == 0) return Decision{.label = kNoMovement, .score = score_of(*side_, side_->decision_function(row), 0)};
  const ml::Classifier& node = *part_[side - 1];
  const Eigen::MatrixXd part_row = input(side);
  const int part = node.predict(part_row)[0];
  return Decision{.label = movement_label(side, part), .score = score_of(node, node.decision_function(part_row), part)};
}

Decision MiTreeDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!finite_window(window)) return rejected_window();
  return decide(features_.compute(window));
}

nlohmann::json MiTreeDecoder::to_json() const {
  if (!calibrated()) throw std::logic_error("bhattacharyya MI tree: to_json before calibrate");
  nlohmann::json j{{"name", kName},
                   {"classifier", options_.classifier_name},
                   {"side", side_->to_json()},
                   {"left_part", part_[0]->to_json()},
                   {"right_part", part_[1]->to_json()}};
  if (options_.standardize_features) {
    j["scalers"] = nlohmann::json::array({scaler_[0].to_json(), scaler_[1].to_json(), scaler_[2].to_json()});
  }
  return j;
}

void MiTreeDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) throw std::invalid_argument("bhattacharyya MI tree: JSON of another decoder");
  side_ = ml::load_classifier(j.at("side"));
  part_[0] = ml::load_classifier(j.at("left_part"));
  part_[1] = ml::load_classifier(j.at("right_part"));
  for (int n = 0; n < 3; ++n) scaler_[n] = j.contains("scalers") ? ml::StandardScaler::from_json(j["scalers"][n]) : ml::StandardScaler{};
}

}  // namespace bcisim::decoders::bhattacharyya
