// The Riemannian reference MI decoders (models/decoders/riemannian_decoder.hpp): MDM and the
// tangent space with logistic regression on simulated calibration sessions (train repetitions
// 0-41, test 42-59, beside the paper's MPCSP decoder on the same split), the JSON round trip, and
// what calibration and decode() refuse. The geometry itself is compared with scipy by
// tests/oracle/test_riemannian_oracle.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "models/decoders/rakshit2020/mi_decoder.hpp"
#include "models/decoders/riemannian_decoder.hpp"
#include "models/ml/classification_metrics.hpp"
#include "tests/decoders/rakshit2020/calibration_fixture.hpp"

using namespace bcisim;
using decoders::Epoch;
using decoders::RiemannianDecoder;
using decoders::RiemannianDecoderOptions;
using decoders::RiemannianMethod;

namespace {

struct Split {
  std::vector<Epoch> train, test;
};

Split split_by_repetition(const std::vector<Epoch>& epochs, int test_from) {
  Split s;
  for (const auto& e : epochs) (e.group >= test_from ? s.test : s.train).push_back(e);
  return s;
}

double kappa_on(const decoders::Decoder& d, const std::vector<Epoch>& test) {
  ml::Labels truth, pred;
  for (const auto& e : test) {
    truth.push_back(e.label);
    pred.push_back(d.decode(e.data).label);
  }
  return ml::cohen_kappa(truth, pred);
}

RiemannianDecoderOptions with_method(RiemannianMethod m) {
  RiemannianDecoderOptions o;
  o.method = m;
  return o;
}

TEST(RiemannianDecoder, FindsTheSimulatedMotorImageryAboveChance) {
  const RiemannianDecoder proto;
  // Same preprocessing as the paper's MI decoder, so the same epochs serve both.
  ASSERT_EQ(proto.preprocess().channels, decoders::MiDecoder().preprocess().channels);
  for (std::uint64_t subject : {0u, 1u}) {
    const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kMi, subject);
    const Split s = split_by_repetition(epochs, 42);
    ASSERT_FALSE(s.train.empty());
    ASSERT_FALSE(s.test.empty());
    auto rng = kernel::RandomStream::from_seed(1);
    for (RiemannianMethod m : {RiemannianMethod::kMdm, RiemannianMethod::kTangentSpace}) {
      RiemannianDecoder d(with_method(m));
      d.calibrate(s.train, rng);
      EXPECT_EQ(d.labels(), (std::vector<int>{0, 1, 2}));
      const double kappa = kappa_on(d, s.test);
      std::printf("[riemannian] subject %llu %s: kappa %.3f on repetitions 42-59\n", static_cast<unsigned long long>(subject),
                  decoders::to_string(m).c_str(), kappa);
      // Three classes with about 5 : 1.5 : 1.5 test windows (the majority class alone is kappa 0).
      EXPECT_GT(kappa, 0.1) << decoders::to_string(m) << " subject " << subject;
    }
  }
}

TEST(RiemannianDecoder, JsonRoundTripDecidesIdentically) {
  const RiemannianDecoder proto;
  const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kMi, 0, 20);
  auto rng = kernel::RandomStream::from_seed(1);
  for (RiemannianMethod m : {RiemannianMethod::kMdm, RiemannianMethod::kTangentSpace}) {
    RiemannianDecoder d(with_method(m));
    d.calibrate(epochs, rng);
    RiemannianDecoder loaded;
    loaded.load_json(nlohmann::json::parse(d.to_json().dump()));
    EXPECT_EQ(loaded.to_json(), d.to_json());
    for (std::size_t i = 0; i < std::min<std::size_t>(epochs.size(), 40); ++i) {
      const auto a = d.decode(epochs[i].data);
      const auto b = loaded.decode(epochs[i].data);
      EXPECT_EQ(a.label, b.label);
      EXPECT_EQ(a.score, b.score);
      EXPECT_GE(a.score, 0.0);
    }
  }
}

TEST(RiemannianDecoder, RefusesWhatItCannotUse) {
  auto rng = kernel::RandomStream::from_seed(2);
  auto epoch = [&](int label, int samples) {
    Epoch e;
    e.data.resize(6, samples);
    for (Eigen::Index r = 0; r < 6; ++r) {
      for (Eigen::Index c = 0; c < samples; ++c) e.data(r, c) = rng.normal();
    }
    e.label = label;
    return e;
  };
  RiemannianDecoder d;
  EXPECT_THROW(d.decode(Eigen::MatrixXd::Zero(6, 200)), std::logic_error);
  EXPECT_THROW(d.calibrate({}, rng), std::invalid_argument);
  EXPECT_THROW(d.calibrate({epoch(1, 200), epoch(2, 200)}, rng), std::invalid_argument);     // no rest (0)
  EXPECT_THROW(d.calibrate({epoch(0, 200), epoch(0, 200)}, rng), std::invalid_argument);     // one label
  EXPECT_THROW(d.calibrate({epoch(0, 200), epoch(1, 100)}, rng), std::invalid_argument);     // two shapes
  d.calibrate({epoch(0, 200), epoch(1, 200), epoch(0, 200), epoch(1, 200), epoch(0, 200), epoch(1, 200), epoch(0, 200), epoch(1, 200)}, rng);
  EXPECT_THROW(d.decode(Eigen::MatrixXd::Zero(6, 100)), std::invalid_argument);
  RiemannianDecoderOptions bad;
  bad.channels.clear();
  EXPECT_THROW(RiemannianDecoder{bad}, std::invalid_argument);
  bad = {};
  bad.high_hz = 150.0;
  EXPECT_THROW(RiemannianDecoder{bad}, std::invalid_argument);
  bad = {};
  bad.classifier = "no_such_classifier";
  EXPECT_THROW(RiemannianDecoder{bad}, std::invalid_argument);
  EXPECT_THROW(decoders::riemannian_method_from_string("mdm2"), std::invalid_argument);
}

}  // namespace
