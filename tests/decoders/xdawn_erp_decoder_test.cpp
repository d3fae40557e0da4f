// The xDAWN reference ERP decoder (models/decoders/xdawn_erp_decoder.hpp) on simulated
// calibration sessions (train repetitions 0-41, test 42-59), its JSON round trip and what it
// refuses. Its filters, features and scores are compared with scipy and sklearn by
// tests/oracle/test_xdawn_oracle.py.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "models/decoders/xdawn_erp_decoder.hpp"
#include "tests/decoders/rakshit2020/calibration_fixture.hpp"

using namespace bcisim;
using decoders::Epoch;
using decoders::XdawnErpDecoder;

namespace {

// The area under the ROC curve of scores for label 1 against label 0 (ties count half).
double auc(const std::vector<double>& scores, const std::vector<int>& labels) {
  double pairs = 0.0, wins = 0.0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    for (std::size_t j = 0; j < scores.size(); ++j) {
      if (labels[i] == 1 && labels[j] == 0) {
        pairs += 1.0;
        wins += scores[i] > scores[j] ? 1.0 : scores[i] == scores[j] ? 0.5 : 0.0;
      }
    }
  }
  return pairs > 0.0 ? wins / pairs : 0.5;
}

TEST(XdawnErpDecoder, SeparatesTheSimulatedP300FromTheRest) {
  const XdawnErpDecoder proto;
  for (std::uint64_t subject : {0u, 1u}) {
    const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kP300, subject, 60, 1.0);
    std::vector<Epoch> train, test;
    for (const auto& e : epochs) (e.group >= 42 ? test : train).push_back(e);
    ASSERT_FALSE(test.empty());
    XdawnErpDecoder d;
    auto rng = kernel::RandomStream::from_seed(1);
    d.calibrate(train, rng);
    std::vector<double> scores;
    std::vector<int> labels;
    for (const auto& e : test) {
      scores.push_back(d.decode(e.data).score);
      labels.push_back(e.label);
    }
    const double a = auc(scores, labels);
    std::printf("[xdawn] subject %llu: test AUC %.3f over %zu windows\n", static_cast<unsigned long long>(subject), a, test.size());
    EXPECT_GT(a, 0.6) << "subject " << subject;
  }
}

TEST(XdawnErpDecoder, JsonRoundTripAndRefusals) {
  const XdawnErpDecoder proto;
  const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kP300, 0, 14, 1.0);
  XdawnErpDecoder d;
  auto rng = kernel::RandomStream::from_seed(1);
  d.calibrate(epochs, rng);
  EXPECT_EQ(d.spatial_filters().rows(), 4);
  EXPECT_EQ(d.spatial_filters().cols(), 9);
  XdawnErpDecoder loaded;
  loaded.load_json(nlohmann::json::parse(d.to_json().dump()));
  EXPECT_EQ(loaded.to_json(), d.to_json());
  for (std::size_t i = 0; i < 20 && i < epochs.size(); ++i) {
    EXPECT_EQ(loaded.decode(epochs[i].data).score, d.decode(epochs[i].data).score);
  }
  EXPECT_THROW(d.decode(Eigen::MatrixXd::Zero(9, 150)), std::invalid_argument);
  XdawnErpDecoder fresh;
  EXPECT_THROW(fresh.decode(Eigen::MatrixXd::Zero(9, 200)), std::logic_error);
  std::vector<Epoch> only_rest;
  for (const auto& e : epochs) {
    if (e.label == 0) only_rest.push_back(e);
  }
  EXPECT_THROW(fresh.calibrate(only_rest, rng), std::invalid_argument);
  decoders::XdawnErpDecoderOptions bad;
  bad.filters = 10;
  EXPECT_THROW(XdawnErpDecoder{bad}, std::invalid_argument);
  bad = {};
  bad.block_samples = 0;
  EXPECT_THROW(XdawnErpDecoder{bad}, std::invalid_argument);
}

}  // namespace
