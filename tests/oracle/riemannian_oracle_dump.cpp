// Dumps the Riemannian geometry of models/ml/spd_geometry.hpp and the two Riemannian decoders of
// models/decoders/riemannian_decoder.hpp as JSON on stdout for test_riemannian_oracle.py, which
// recomputes everything with scipy.linalg (logm, sqrtm, eigvalsh), numpy and sklearn. The epochs
// are generated here from kernel RandomStreams and written into the dump, so Python sees exactly
// our numbers.
//
//   riemannian_oracle_dump        JSON on stdout
#include <cmath>
#include <iostream>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/riemannian_decoder.hpp"
#include "models/ml/json_matrix.hpp"
#include "models/ml/logistic_regression.hpp"
#include "models/ml/spd_geometry.hpp"

namespace {

using bcisim::kernel::RandomStream;
using bcisim::ml::matrix_to_json;
using bcisim::ml::vector_to_json;
using nlohmann::json;
namespace spd = bcisim::ml::spd;
namespace dec = bcisim::decoders;

// Six channels: a fixed random mixing of six sources whose variances depend on the class (rest 0:
// all 1; "left" 1: source 0 attenuated by 15 %, source 1 15 % louder; "right" 2: the reverse), as
// ERD/ERS would; weak enough that the decoders err on part of the test epochs (labels compared).
Eigen::MatrixXd make_epoch(int label, const Eigen::MatrixXd& mixing, int samples, RandomStream& rng) {
  Eigen::MatrixXd s(6, samples);
  for (int t = 0; t < samples; ++t) {
    for (int c = 0; c < 6; ++c) s(c, t) = rng.normal();
  }
  if (label == 1) {
    s.row(0) *= 0.85;
    s.row(1) *= 1.15;
  } else if (label == 2) {
    s.row(0) *= 1.15;
    s.row(1) *= 0.85;
  }
  return mixing * s;
}

json matrices_json(const std::vector<Eigen::MatrixXd>& m) {
  json out = json::array();
  for (const auto& x : m) out.push_back(matrix_to_json(x));
  return out;
}

}  // namespace

int main() {
  auto rng = RandomStream::from_seed(20120401);
  Eigen::MatrixXd mixing(6, 6);
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      const double v = rng.normal(0.0, 0.5);
      mixing(r, c) = (r == c ? 2.0 : 0.0) + v;
    }
  }
  std::vector<dec::Epoch> train, test;
  for (int i = 0; i < 90; ++i) train.push_back({make_epoch(i % 3, mixing, 200, rng), i % 3, 0});
  for (int i = 0; i < 45; ++i) test.push_back({make_epoch(i % 3, mixing, 200, rng), i % 3, 0});

  json out;
  // Matrix functions of one covariance of each estimator.
  json functions = json::array();
  for (auto e : {spd::CovarianceEstimator::kSample, spd::CovarianceEstimator::kSampleBiased, spd::CovarianceEstimator::kLedoitWolf}) {
    const Eigen::MatrixXd c = spd::epoch_covariance(train[0].data, e);
    functions.push_back({{"estimator", e == spd::CovarianceEstimator::kSample ? "cov" : e == spd::CovarianceEstimator::kSampleBiased ? "scm" : "lwf"},
                         {"covariance", matrix_to_json(c)},
                         {"sqrtm", matrix_to_json(spd::sqrtm(c))},
                         {"invsqrtm", matrix_to_json(spd::invsqrtm(c))},
                         {"logm", matrix_to_json(spd::logm(c))},
                         {"expm_of_logm", matrix_to_json(spd::expm_symmetric(spd::logm(c)))}});
  }
  out["epoch"] = matrix_to_json(train[0].data);
  out["functions"] = functions;

  // The Riemannian mean, distances and tangent vectors on the 'scm' covariances.
  std::vector<Eigen::MatrixXd> covs;
  for (const auto& e : train) covs.push_back(spd::epoch_covariance(e.data, spd::CovarianceEstimator::kSampleBiased));
  const spd::MeanResult mean = spd::riemannian_mean(covs);
  json distances = json::array();
  for (std::size_t i = 0; i < 10; ++i) distances.push_back(spd::distance(covs[i], covs[i + 10]));
  out["covariances"] = matrices_json(covs);
  out["mean"] = {{"matrix", matrix_to_json(mean.mean)}, {"iterations", mean.iterations}, {"converged", mean.converged},
                 {"gradient_norm", mean.gradient_norm}};
  out["distances_i_i_plus_10"] = distances;
  out["tangent_space"] = matrix_to_json(spd::tangent_space(covs, mean.mean));

  // The two decoders on the same epochs.
  json x_train = json::array(), y_train = json::array(), x_test = json::array(), y_test = json::array();
  for (const auto& e : train) {
    x_train.push_back(matrix_to_json(e.data));
    y_train.push_back(e.label);
  }
  for (const auto& e : test) {
    x_test.push_back(matrix_to_json(e.data));
    y_test.push_back(e.label);
  }
  out["x_train"] = x_train;
  out["y_train"] = y_train;
  out["x_test"] = x_test;
  out["y_test"] = y_test;
  auto no_draws = RandomStream::from_seed(1);
  dec::RiemannianDecoderOptions mdm_options;
  mdm_options.method = dec::RiemannianMethod::kMdm;
  mdm_options.window_s = 1.0;
  dec::RiemannianDecoder mdm(mdm_options);
  mdm.calibrate(train, no_draws);
  dec::RiemannianDecoderOptions ts_options;
  ts_options.method = dec::RiemannianMethod::kTangentSpace;
  dec::RiemannianDecoder ts(ts_options);
  ts.calibrate(train, no_draws);
  json mdm_labels = json::array(), ts_labels = json::array(), ts_features = json::array();
  for (const auto& e : test) {
    mdm_labels.push_back(mdm.decode(e.data).label);
    ts_labels.push_back(ts.decode(e.data).label);
    ts_features.push_back(vector_to_json(ts.tangent_features(e.data)));
  }
  out["mdm"] = {{"class_means", matrices_json(mdm.class_means())}, {"labels", mdm_labels}};
  out["tangent_space_lr"] = {{"reference", matrix_to_json(ts.reference())}, {"test_features", ts_features}, {"labels", ts_labels}};

  // Logistic regression alone (two and three classes) on the tangent features of the training set.
  const Eigen::MatrixXd tf = spd::tangent_space(covs, mean.mean);
  json lr = json::array();
  for (int classes : {2, 3}) {
    std::vector<int> y;
    std::vector<Eigen::Index> rows;
    for (std::size_t i = 0; i < train.size(); ++i) {
      if (train[i].label < classes) {
        y.push_back(train[i].label);
        rows.push_back(static_cast<Eigen::Index>(i));
      }
    }
    Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), tf.cols());
    for (std::size_t k = 0; k < rows.size(); ++k) x.row(static_cast<Eigen::Index>(k)) = tf.row(rows[k]);
    bcisim::ml::LogisticRegression model;
    model.fit(x, y);
    lr.push_back({{"classes", classes}, {"x", matrix_to_json(x)}, {"y", y}, {"decision", matrix_to_json(model.decision_function(x))}});
  }
  out["logistic_regression"] = lr;
  std::cout << out.dump() << "\n";
  return 0;
}
