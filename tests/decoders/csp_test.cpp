// CSP family (models/decoders/csp.hpp): classical and magnitude-phase CSP on data whose answer is
// known, and the MIBIF mutual-information selection.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/csp.hpp"
#include "models/dsp/hilbert.hpp"

using namespace bcisim;
using decoders::ComplexCsp;
using decoders::Csp;

namespace {

// Independent channels with per-channel standard deviations sd (channels x samples).
std::vector<Eigen::MatrixXd> gaussian_epochs(const Eigen::VectorXd& sd, int epochs, int samples, kernel::RandomStream& rng) {
  std::vector<Eigen::MatrixXd> out;
  for (int e = 0; e < epochs; ++e) {
    Eigen::MatrixXd x(sd.size(), samples);
    for (Eigen::Index c = 0; c < sd.size(); ++c)
      for (int t = 0; t < samples; ++t) x(c, t) = sd(c) * rng.normal();
    out.push_back(x);
  }
  return out;
}

}  // namespace

TEST(Csp, DiagonalCovariancesGiveChannelFiltersAndKnownEigenvalues) {
  auto rng = kernel::RandomStream::from_seed(1);
  Eigen::VectorXd sd_a = Eigen::VectorXd::Ones(6), sd_b = Eigen::VectorXd::Ones(6);
  sd_a(0) = 2.0;  // var 4 vs 1 -> lambda = 4 / 5
  sd_b(5) = 2.0;  // var 1 vs 4 -> lambda = 1 / 5
  sd_a(2) = 1.5;  // var 2.25 vs 1 -> lambda = 2.25 / 3.25 (the second largest)
  const auto a = gaussian_epochs(sd_a, 200, 100, rng);
  const auto b = gaussian_epochs(sd_b, 200, 100, rng);
  Csp csp;
  csp.fit(a, b, 2);
  ASSERT_EQ(csp.filters().rows(), 4);
  EXPECT_NEAR(csp.eigenvalues()(0), 0.8, 0.01);
  EXPECT_NEAR(csp.eigenvalues()(1), 2.25 / 3.25, 0.01);
  EXPECT_NEAR(csp.eigenvalues()(2), 0.2, 0.01);
  // The extreme filters point at channels 0 and 5.
  const Eigen::VectorXd w0 = csp.filters().row(0).cwiseAbs();
  const Eigen::VectorXd w2 = csp.filters().row(2).cwiseAbs();
  Eigen::Index i0 = 0, i2 = 0;
  w0.maxCoeff(&i0);
  w2.maxCoeff(&i2);
  EXPECT_EQ(i0, 0);
  EXPECT_EQ(i2, 5);
  EXPECT_GT(w0(0), 10.0 * w0.tail(5).maxCoeff());
  // Log-power features separate the classes: feature 0 is larger for a, feature 2 for b.
  const Eigen::VectorXd fa = csp.features(a.front()), fb = csp.features(b.front());
  EXPECT_GT(fa(0) - fb(0), 0.8);  // about log 4
  EXPECT_LT(fa(2) - fb(2), -0.8);
  // Round trip.
  Csp back;
  back.load_json(nlohmann::json::parse(csp.to_json().dump()));
  EXPECT_EQ(back.features(a[3]), csp.features(a[3]));
}

// Issue 17: a singular C_a + C_b (a flat channel, a duplicated channel, fewer samples than
// channels) or a non-finite one is refused with its reason, by both kinds of CSP; the paper's CSP
// has no regularisation (mne's CSP with reg=None raises there too), and shrinkage > 0 is the
// documented way to regularise it, giving finite filters and features.
TEST(Csp, ASingularOrNonFiniteCovarianceIsRefusedWithItsReason) {
  const auto analytic = [](const std::vector<Eigen::MatrixXd>& epochs) {
    std::vector<Eigen::MatrixXcd> out;
    for (const auto& e : epochs) out.push_back(dsp::analytic_signal_rows(e));
    return out;
  };
  const auto expect_refused = [&](const std::vector<Eigen::MatrixXd>& a, const std::vector<Eigen::MatrixXd>& b, const std::string& what,
                                  const std::string& reason) {
    for (const bool complex : {false, true}) {
      std::string message;
      try {
        if (complex) {
          ComplexCsp().fit(analytic(a), analytic(b), 2);
        } else {
          Csp().fit(a, b, 2);
        }
      } catch (const std::invalid_argument& e) {
        message = e.what();
      }
      EXPECT_NE(message.find(reason), std::string::npos) << what << (complex ? " (mpcsp): " : " (csp): ") << message;
      EXPECT_NE(message.find(complex ? "mpcsp: " : "csp: "), std::string::npos) << what << ": " << message;
    }
  };
  auto rng = kernel::RandomStream::from_seed(4);
  const Eigen::VectorXd sd = Eigen::VectorXd::Ones(6);
  const auto a = gaussian_epochs(sd, 20, 100, rng);
  const auto b = gaussian_epochs(sd, 20, 100, rng);

  auto flat_a = a, flat_b = b;  // an electrode that records nothing
  for (auto* set : {&flat_a, &flat_b})
    for (auto& e : *set) e.row(3).setZero();
  expect_refused(flat_a, flat_b, "flat channel", "C_a + C_b is singular");

  auto dup_a = a, dup_b = b;  // two channels wired to the same electrode
  for (auto* set : {&dup_a, &dup_b})
    for (auto& e : *set) e.row(4) = e.row(1);
  expect_refused(dup_a, dup_b, "duplicated channel", "C_a + C_b is singular");

  // One epoch of two samples per class: four samples cannot span six channels.
  const auto few_a = gaussian_epochs(sd, 1, 2, rng), few_b = gaussian_epochs(sd, 1, 2, rng);
  expect_refused(few_a, few_b, "too few samples", "C_a + C_b is singular");

  auto nan_a = a;
  nan_a[5](2, 17) = std::nan("");
  expect_refused(nan_a, b, "NaN", "C_a + C_b is not finite");

  // Regularised, the same flat-channel data give finite filters and features.
  Csp csp;
  ASSERT_NO_THROW(csp.fit(flat_a, flat_b, 2, 0.1));
  EXPECT_TRUE(csp.filters().allFinite());
  EXPECT_TRUE(csp.eigenvalues().allFinite());
  EXPECT_TRUE(csp.features(flat_a.front()).allFinite());
  ComplexCsp mpcsp;
  ASSERT_NO_THROW(mpcsp.fit(analytic(flat_a), analytic(flat_b), 2, 0.1));
  EXPECT_TRUE(mpcsp.filters().allFinite());
  EXPECT_TRUE(mpcsp.features(analytic(flat_a).front()).allFinite());
  // And the sound data still fit (the check cannot pass by refusing everything).
  EXPECT_NO_THROW(Csp().fit(a, b, 2));
  EXPECT_NO_THROW(ComplexCsp().fit(analytic(a), analytic(b), 2));
}

TEST(Csp, MagnitudePhaseSolvesTheHermitianPencil) {
  auto rng = kernel::RandomStream::from_seed(2);
  // Two channels sharing a 12 Hz rhythm; class a: in phase, class b: 90 degrees apart, equal
  // amplitudes. Classical zero-lag covariances see cos(phase) only; the analytic covariance sees
  // the phase itself.
  auto make = [&](double phase, int n) {
    std::vector<Eigen::MatrixXcd> out;
    for (int e = 0; e < n; ++e) {
      Eigen::MatrixXd x(4, 200);
      const double p0 = rng.uniform(0.0, 2.0 * M_PI);
      for (int t = 0; t < 200; ++t) {
        const double arg = 2.0 * M_PI * 12.0 * t / 200.0 + p0;
        x(0, t) = std::sin(arg) + 0.3 * rng.normal();
        x(1, t) = std::sin(arg + phase) + 0.3 * rng.normal();
        x(2, t) = rng.normal();
        x(3, t) = rng.normal();
      }
      out.push_back(dsp::analytic_signal_rows(x));
    }
    return out;
  };
  const auto a = make(0.0, 40), b = make(M_PI / 2.0, 40);
  ComplexCsp csp;
  csp.fit(a, b, 2);
  const Eigen::MatrixXcd ca = decoders::concatenated_covariance(a), cb = decoders::concatenated_covariance(b);
  for (Eigen::Index k = 0; k < 4; ++k) {
    const Eigen::VectorXcd w = csp.filters().row(k).adjoint();
    const Eigen::VectorXcd r = ca * w - csp.eigenvalues()(k) * (ca + cb) * w;
    EXPECT_LT(r.norm(), 1e-10 * w.norm() * ca.norm());
  }
  EXPECT_GT(csp.eigenvalues()(0), 0.6);
  EXPECT_LT(csp.eigenvalues()(2), 0.4);
  const Eigen::VectorXd fa = csp.features(a[0]), fb = csp.features(b[0]);
  EXPECT_GT(fa(0) - fb(0), 0.3);
  ComplexCsp back;
  back.load_json(nlohmann::json::parse(csp.to_json().dump()));
  EXPECT_EQ(back.features(b[1]), csp.features(b[1]));
}

TEST(Csp, ParzenMutualInformationAndMibifPartners) {
  auto rng = kernel::RandomStream::from_seed(3);
  const int n = 200;
  std::vector<int> y(n);
  Eigen::MatrixXd x(n, 8);  // 2 bands x (2 pairs = 4 features)
  for (int i = 0; i < n; ++i) {
    y[static_cast<std::size_t>(i)] = i % 2;
    for (int c = 0; c < 8; ++c) x(i, c) = rng.normal();
    x(i, 5) += 10.0 * y[static_cast<std::size_t>(i)];  // band 1, feature 1: separates perfectly
  }
  EXPECT_NEAR(decoders::parzen_mutual_information(x.col(5), y), 1.0, 0.02);
  EXPECT_LT(decoders::parzen_mutual_information(x.col(0), y), 0.1);
  // k = 1: column 5 and its pair partner in band 1 (local 1 <-> 3 -> column 7).
  EXPECT_EQ(decoders::mibif_select(x, y, 1, 2), (std::vector<int>{5, 7}));
}
