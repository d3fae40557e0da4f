#include "models/dsp/common_average_reference.hpp"

#include <gtest/gtest.h>

#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

TEST(CommonAverageReference, RemovesTheCommonModeAndKeepsDifferences) {
  Eigen::MatrixXd x(9, 200);
  const Eigen::VectorXd common = testing::white_noise(200, 1, 10.0);
  for (int c = 0; c < 9; ++c) {
    x.row(c) = (testing::white_noise(200, 10 + c) + common).transpose();
  }
  const Eigen::MatrixXd before = x;
  common_average_reference(x);
  EXPECT_LT(x.colwise().sum().cwiseAbs().maxCoeff(), 1e-12);  // per-sample mean is zero
  EXPECT_LT(((x.row(2) - x.row(5)) - (before.row(2) - before.row(5))).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CommonAverageReference, SubsetMeanIsSubtractedFromAllChannels) {
  Eigen::MatrixXd x(4, 3);
  x << 1, 2, 3,
       3, 4, 5,
       10, 10, 10,
       0, 0, 0;
  common_average_reference(x, {0, 1});
  Eigen::MatrixXd expected(4, 3);
  expected << -1, -1, -1,
               1, 1, 1,
               8, 7, 6,
              -2, -3, -4;
  EXPECT_EQ((x - expected).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(common_average_reference(x, {4}), std::out_of_range);
}

}  // namespace
}  // namespace bcisim::dsp
