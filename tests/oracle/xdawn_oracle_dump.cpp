// Dumps the xDAWN spatial filters and the features of the xDAWN ERP decoder
// (models/decoders/xdawn_erp_decoder.hpp) as JSON on stdout for test_xdawn_oracle.py, which
// recomputes them with scipy.linalg.eigh and sklearn. The epochs are generated here from kernel
// RandomStreams and written into the dump, so Python sees exactly our numbers.
//
//   xdawn_oracle_dump        JSON on stdout
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/xdawn_erp_decoder.hpp"
#include "models/ml/json_matrix.hpp"

namespace {

using bcisim::kernel::RandomStream;
using nlohmann::json;
namespace dec = bcisim::decoders;

// Nine channels of spatially mixed noise; a target epoch adds a P300-like bump (a Gaussian at
// 300 ms, 1.5 uV at its strongest channel, a fixed topography) whose latency jitters by +-30 ms.
dec::Epoch make_epoch(int label, const Eigen::MatrixXd& mixing, const Eigen::VectorXd& topography, RandomStream& rng) {
  constexpr int kSamples = 200;
  Eigen::MatrixXd s(9, kSamples);
  for (int c = 0; c < 9; ++c) {
    for (int t = 0; t < kSamples; ++t) s(c, t) = rng.normal(0.0, 4.0);
  }
  Eigen::MatrixXd x = mixing * s;
  if (label == 1) {
    const double latency = 0.3 + rng.uniform(-0.03, 0.03);
    for (int t = 0; t < kSamples; ++t) {
      const double u = (t / 200.0 - latency) / 0.06;
      x.col(t) += 1.5 * std::exp(-0.5 * u * u) * topography;
    }
  }
  return {x, label, 0};
}

}  // namespace

int main() {
  auto rng = RandomStream::from_seed(20090801);
  Eigen::MatrixXd mixing(9, 9);
  for (int r = 0; r < 9; ++r) {
    for (int c = 0; c < 9; ++c) {
      const double v = rng.normal(0.0, 0.4);
      mixing(r, c) = (r == c ? 1.0 : 0.0) + v;
    }
  }
  Eigen::VectorXd topography(9);
  topography << 0.5, 0.4, 0.4, 0.8, 0.7, 0.7, 1.0, 0.3, 0.3;  // Fz C3 C4 Cz P3 P4 Pz O1 O2
  std::vector<dec::Epoch> train, test;
  for (int i = 0; i < 120; ++i) train.push_back(make_epoch(i % 4 == 0 ? 1 : 0, mixing, topography, rng));
  for (int i = 0; i < 60; ++i) test.push_back(make_epoch(i % 4 == 0 ? 1 : 0, mixing, topography, rng));
  dec::XdawnErpDecoder d;
  auto no_draws = RandomStream::from_seed(1);
  d.calibrate(train, no_draws);
  json x_train = json::array(), y_train = json::array(), x_test = json::array(), y_test = json::array(), f_test = json::array(),
       scores = json::array();
  for (const auto& e : train) {
    x_train.push_back(bcisim::ml::matrix_to_json(e.data));
    y_train.push_back(e.label);
  }
  for (const auto& e : test) {
    x_test.push_back(bcisim::ml::matrix_to_json(e.data));
    y_test.push_back(e.label);
    f_test.push_back(bcisim::ml::vector_to_json(d.features(e.data)));
    scores.push_back(d.decode(e.data).score);
  }
  json out{{"filters", d.options().filters}, {"block_samples", d.options().block_samples},  {"spatial_filters", bcisim::ml::matrix_to_json(d.spatial_filters())},
           {"x_train", x_train},            {"y_train", y_train},                         {"x_test", x_test},
           {"y_test", y_test},              {"features_test", f_test},                    {"scores_test", scores}};
  std::cout << out.dump() << "\n";
  return 0;
}
