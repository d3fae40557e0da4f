// Dumps classical CSP results (models/decoders/csp.hpp) as JSON on stdout for
// test_csp_oracle.py, which fits mne.decoding.CSP on the same epochs. The epochs are generated
// here from kernel RandomStreams and written into the dump, so Python sees exactly our numbers.
//
//   csp_oracle_dump        JSON on stdout
#include <cmath>
#include <iostream>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/csp.hpp"
#include "models/ml/json_matrix.hpp"

namespace {

using bcisim::decoders::Csp;
using bcisim::kernel::RandomStream;
using nlohmann::json;

// Six channels: a fixed random mixing of six sources whose variances depend on the class (two
// discriminative sources, one per class, as an ERD would give) plus a 12 Hz rhythm.
Eigen::MatrixXd make_epoch(int label, const Eigen::MatrixXd& mixing, int samples, RandomStream& rng) {
  Eigen::MatrixXd s(6, samples);
  const double phase = rng.uniform(0.0, 6.283185307179586);
  for (int t = 0; t < samples; ++t) {
    for (int c = 0; c < 6; ++c) s(c, t) = rng.normal();
    s(0, t) *= label == 0 ? 3.0 : 1.0;
    s(1, t) *= label == 1 ? 2.5 : 1.0;
    s(2, t) += (label == 0 ? 2.0 : 1.2) * std::sin(2.0 * 3.141592653589793 * 12.0 * t / 200.0 + phase);
  }
  return mixing * s;
}

json epochs_json(const std::vector<Eigen::MatrixXd>& e) {
  json out = json::array();
  for (const auto& x : e) out.push_back(bcisim::ml::matrix_to_json(x));
  return out;
}

}  // namespace

int main() {
  auto rng = RandomStream::from_seed(20200417);
  json cases = json::array();
  for (int pairs : {1, 2, 3}) {
    Eigen::MatrixXd mixing(6, 6);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) mixing(r, c) = (r == c ? 2.0 : 0.0) + rng.normal(0.0, 0.6);
    const int samples = pairs == 3 ? 40 : 200;  // 0.2 s and 1 s at 200 Hz
    std::vector<Eigen::MatrixXd> train, test, a, b;
    std::vector<int> y_train, y_test;
    for (int i = 0; i < 120; ++i) {
      const int label = i % 2;
      train.push_back(make_epoch(label, mixing, samples, rng));
      y_train.push_back(label);
      (label == 0 ? a : b).push_back(train.back());
    }
    for (int i = 0; i < 40; ++i) {
      const int label = i % 2;
      test.push_back(make_epoch(label, mixing, samples, rng));
      y_test.push_back(label);
    }
    Csp csp;
    csp.fit(a, b, pairs);  // class a = label 0, mne's covs[0]
    json f_train = json::array(), f_test = json::array();
    for (const auto& x : train) f_train.push_back(bcisim::ml::vector_to_json(csp.features(x)));
    for (const auto& x : test) f_test.push_back(bcisim::ml::vector_to_json(csp.features(x)));
    cases.push_back({{"pairs", pairs},
                     {"x_train", epochs_json(train)},
                     {"y_train", y_train},
                     {"x_test", epochs_json(test)},
                     {"y_test", y_test},
                     {"filters", bcisim::ml::matrix_to_json(csp.filters())},
                     {"eigenvalues", bcisim::ml::vector_to_json(csp.eigenvalues())},
                     {"features_train", f_train},
                     {"features_test", f_test}});
  }
  std::cout << json{{"cases", cases}}.dump() << "\n";
  return 0;
}
