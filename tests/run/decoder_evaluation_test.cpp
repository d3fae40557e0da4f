#include <gtest/gtest.h>

#include <set>

#include "engine/run/decoding/decoder_evaluation.hpp"

using namespace bcisim;

namespace {
// Decides by the epoch's mean: 0 below 0.5, 1 below 1.5, else 2; records what it was trained on.
class MeanDecoder : public decoders::Decoder {
 public:
  explicit MeanDecoder(std::vector<std::set<int>>* seen) : seen_(seen) {}
  std::string name() const override { return "mean"; }
  const decoders::PreprocessSpec& preprocess() const override { return spec_; }
  double window_s() const override { return 1.0; }
  double processing_time_s() const override { return 0.0; }
  std::vector<int> labels() const override { return {0, 1, 2}; }
  void calibrate(const std::vector<decoders::Epoch>& epochs, kernel::RandomStream&) override {
    std::set<int> groups;
    for (const auto& e : epochs) groups.insert(e.group);
    seen_->push_back(groups);
  }
  decoders::Decision decode(const Eigen::MatrixXd& w) const override {
    const double m = w.mean();
    return {m < 0.5 ? 0 : (m < 1.5 ? 1 : 2), m};
  }
  nlohmann::json to_json() const override { return {}; }
  void load_json(const nlohmann::json&) override {}

 private:
  decoders::PreprocessSpec spec_;
  std::vector<std::set<int>>* seen_;
};

std::vector<decoders::Epoch> epochs(int repetitions) {
  std::vector<decoders::Epoch> out;
  for (int rep = 0; rep < repetitions; ++rep) {
    for (int label : {0, 1, 2, 2}) {
      decoders::Epoch e;
      // Repetition 3's class-2 epochs look like class 1: one error per such epoch.
      const double value = (rep == 3 && label == 2) ? 1.0 : label;
      e.data = Eigen::MatrixXd::Constant(2, 4, value);
      e.label = label;
      e.group = rep;
      out.push_back(e);
    }
  }
  return out;
}
}  // namespace

TEST(DecoderEvaluation, InstancesAreContiguousBlocksOfRepetitions) {
  EXPECT_EQ(run::instance_of(0, 7, 60), 0);
  EXPECT_EQ(run::instance_of(8, 7, 60), 0);
  EXPECT_EQ(run::instance_of(9, 7, 60), 1);
  EXPECT_EQ(run::instance_of(59, 7, 60), 6);
}

TEST(DecoderEvaluation, ByInstanceTrainsWithoutTheTestBlockAndPoolsMetrics) {
  std::vector<std::set<int>> seen;
  kernel::RandomStream rng(kernel::StreamKey{.seed = 1, .path = "eval"});
  const auto r = run::evaluate_by_instances([&] { return std::make_unique<MeanDecoder>(&seen); }, epochs(14), 7, 14, rng);
  ASSERT_EQ(seen.size(), 7u);
  for (std::size_t fold = 0; fold < 7; ++fold) {
    EXPECT_EQ(seen[fold].size(), 12u);  // 14 repetitions, 2 per block held out
    EXPECT_EQ(seen[fold].count(static_cast<int>(2 * fold)), 0u);
  }
  // 56 epochs, 2 wrong (repetition 3's class-2 epochs decoded as 1).
  EXPECT_NEAR(r.ca_percent, 100.0 * 54 / 56, 1e-12);
  EXPECT_EQ(r.fold_ca_percent.size(), 7u);
  EXPECT_NEAR(r.fold_ca_percent[1], 100.0 * 6 / 8, 1e-12);  // block 1 = repetitions 2, 3
  EXPECT_DOUBLE_EQ(r.tpr, 1.0);  // every present signal was detected (as some class)
  EXPECT_DOUBLE_EQ(r.fpr, 0.0);
  EXPECT_LT(r.kappa, 1.0);
  EXPECT_GT(r.kappa, 0.9);
}

TEST(DecoderEvaluation, KFoldCoversEveryEpochOnce) {
  std::vector<std::set<int>> seen;
  kernel::RandomStream rng(kernel::StreamKey{.seed = 2, .path = "eval"});
  const auto r = run::evaluate_k_fold([&] { return std::make_unique<MeanDecoder>(&seen); }, epochs(10), 10, rng);
  EXPECT_EQ(r.truth.size(), 40u);
  EXPECT_EQ(seen.size(), 10u);
}
