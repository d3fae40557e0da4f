#include "models/dsp/aar_rls.hpp"

#include <gtest/gtest.h>

#include "test_signals.hpp"

namespace bcisim::dsp {
namespace {

TEST(AarRls, ConvergesToTheCoefficientsOfAStationaryAr2Process) {
  // Paper Sec. III.D uses UC = 0.008; with the true model of order 2 the estimate fluctuates
  // around the truth with a memory of ~1/UC samples.
  const Eigen::VectorXd y = testing::ar2_process(20000, -1.2, 0.6, 21);
  const Eigen::MatrixXd traj = aar_rls(y, {2, 0.008, 1.0});
  ASSERT_EQ(traj.rows(), 2);
  ASSERT_EQ(traj.cols(), 20000);
  const Eigen::VectorXd mean = traj.rightCols(10000).rowwise().mean();
  EXPECT_NEAR(mean(0), -1.2, 0.02);
  EXPECT_NEAR(mean(1), 0.6, 0.02);
  // Individual estimates stay close too (memory 125 samples -> sd ~ 0.05).
  EXPECT_LT((traj.rightCols(10000).row(0).array() + 1.2).abs().maxCoeff(), 0.3);
}

TEST(AarRls, OverParameterisedModelStillFindsTheProcess) {
  // AAR(6) as in the paper on an AR(2) process: the extra coefficients hover around zero.
  const Eigen::VectorXd y = testing::ar2_process(20000, -1.2, 0.6, 22);
  const Eigen::MatrixXd traj = aar_rls(y, {6, 0.008, 1.0});
  const Eigen::VectorXd mean = traj.rightCols(10000).rowwise().mean();
  EXPECT_NEAR(mean(0), -1.2, 0.05);
  EXPECT_NEAR(mean(1), 0.6, 0.05);
  for (int k = 2; k < 6; ++k) EXPECT_NEAR(mean(k), 0.0, 0.05) << k;
}

TEST(AarRls, InitialisationAndOnlineEqualsBatch) {
  AarRls rls({3, 0.01, 1.0});
  EXPECT_EQ(rls.coefficients().cwiseAbs().maxCoeff(), 0.0);  // a(0) = 0
  // First sample: phi = 0, so no update and e = y.
  EXPECT_EQ(rls.update(2.0), 2.0);
  EXPECT_EQ(rls.coefficients().cwiseAbs().maxCoeff(), 0.0);
  const Eigen::VectorXd y = testing::white_noise(300, 4);
  const Eigen::MatrixXd traj = aar_rls(y, {3, 0.01, 1.0});
  rls.reset();
  for (Eigen::Index t = 0; t < y.size(); ++t) rls.update(y(t));
  EXPECT_EQ((rls.coefficients() - traj.col(299)).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(AarRls({0, 0.008, 1.0}), std::invalid_argument);
  EXPECT_THROW(AarRls({6, 1.0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace bcisim::dsp
