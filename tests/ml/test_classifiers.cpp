// Classifier toolkit: every classifier separates simple synthetic problems (binary and
// three-class, arbitrary label values), JSON round trips are bit-exact, and the common interface
// behaves the same for all (shapes, sign convention, errors). Agreement with scikit-learn is the
// oracle's job (tests/oracle/test_ml_oracle.py).
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "engine/kernel/random.hpp"
#include "models/ml/classification_metrics.hpp"
#include "models/ml/classifier_factory.hpp"
#include "models/ml/knn.hpp"
#include "models/ml/lda.hpp"
#include "models/ml/linear_svm.hpp"
#include "models/ml/mlp.hpp"
#include "models/ml/standard_scaler.hpp"
#include "models/ml/svc.hpp"

namespace bcisim::ml {
namespace {

using kernel::RandomStream;

struct Data {
  Eigen::MatrixXd x;
  Labels y;
};

// Well separated Gaussian classes: class c centred at separation * e_c (in d dimensions).
Data gaussian_classes(const Labels& labels, int n, int d, double separation, std::uint64_t seed) {
  RandomStream rng = RandomStream::from_seed(seed);
  Data out{Eigen::MatrixXd(n, d), Labels(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(i) % labels.size();
    for (int f = 0; f < d; ++f) {
      out.x(i, f) = rng.normal() + (static_cast<std::size_t>(f) == c ? separation : 0.0);
    }
    out.y[static_cast<std::size_t>(i)] = labels[c];
  }
  return out;
}

class EveryClassifier : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryClassifier, SeparatesTwoClassesWithArbitraryLabels) {
  const Data train = gaussian_classes({-4, 10}, 200, 4, 4.0, 1);
  const Data test = gaussian_classes({-4, 10}, 400, 4, 4.0, 2);
  auto clf = make_classifier(GetParam());
  clf->fit(train.x, train.y);
  EXPECT_EQ(clf->classes(), (Labels{-4, 10}));
  const Labels pred = clf->predict(test.x);
  EXPECT_GE(accuracy_percent(test.y, pred), 95.0) << clf->name();
  // Binary scores: one column, positive means classes()[1] (except kNN/SVC, whose predictions
  // come from votes but agree with the sign off ties).
  const Eigen::MatrixXd s = clf->decision_function(test.x);
  ASSERT_EQ(s.rows(), test.x.rows());
  ASSERT_EQ(s.cols(), 1);
  for (Eigen::Index i = 0; i < s.rows(); ++i) {
    if (s(i, 0) != 0.0) {
      EXPECT_EQ(pred[static_cast<std::size_t>(i)], s(i, 0) > 0.0 ? 10 : -4) << clf->name();
    }
  }
}

TEST_P(EveryClassifier, SeparatesThreeClasses) {
  const Data train = gaussian_classes({1, 4, 8}, 300, 5, 4.0, 3);
  const Data test = gaussian_classes({1, 4, 8}, 600, 5, 4.0, 4);
  auto clf = make_classifier(GetParam());
  clf->fit(train.x, train.y);
  const Labels pred = clf->predict(test.x);
  EXPECT_GE(accuracy_percent(test.y, pred), 93.0) << clf->name();
  const Eigen::MatrixXd s = clf->decision_function(test.x);
  EXPECT_EQ(s.cols(), 3);
  EXPECT_EQ(clf->n_classes(), 3);
  EXPECT_EQ(clf->n_features(), 5);
}

TEST_P(EveryClassifier, JsonRoundTripIsBitExact) {
  for (const Labels& labels : {Labels{0, 1}, Labels{2, 5, 9}}) {
    const Data train = gaussian_classes(labels, 150, 4, 2.0, 5);
    const Data test = gaussian_classes(labels, 200, 4, 2.0, 6);
    auto clf = make_classifier(GetParam());
    clf->fit(train.x, train.y);
    const std::string text = clf->to_json().dump();
    const auto loaded = load_classifier(nlohmann::json::parse(text));
    EXPECT_EQ(loaded->name(), clf->name());
    EXPECT_EQ(loaded->classes(), clf->classes());
    EXPECT_EQ(loaded->predict(test.x), clf->predict(test.x));
    const Eigen::MatrixXd a = clf->decision_function(test.x);
    const Eigen::MatrixXd b = loaded->decision_function(test.x);
    ASSERT_EQ(a.rows(), b.rows());
    ASSERT_EQ(a.cols(), b.cols());
    EXPECT_TRUE((a.array() == b.array()).all()) << clf->name() << " scores changed on reload";
    // Saving the reloaded model gives the same text.
    EXPECT_EQ(loaded->to_json().dump(), text);
  }
}

TEST_P(EveryClassifier, RefitIsDeterministic) {
  const Data train = gaussian_classes({0, 1, 2}, 150, 4, 1.5, 7);
  auto a = make_classifier(GetParam());
  auto b = make_classifier(GetParam());
  a->fit(train.x, train.y);
  std::srand(12345);  // the C library's global RNG must not matter (libsvm/liblinear use rand())
  for (int i = 0; i < 17; ++i) (void)std::rand();
  b->fit(train.x, train.y);
  EXPECT_EQ(a->to_json().dump(), b->to_json().dump());
}

TEST_P(EveryClassifier, RejectsBadInput) {
  auto clf = make_classifier(GetParam());
  const Data train = gaussian_classes({0, 1}, 40, 3, 3.0, 8);
  EXPECT_THROW(clf->predict(train.x), std::logic_error);
  EXPECT_THROW(clf->to_json(), std::logic_error);
  EXPECT_THROW(clf->fit(train.x, Labels(40, 1)), std::invalid_argument);  // one class
  EXPECT_THROW(clf->fit(train.x, Labels(39, 1)), std::invalid_argument);  // length mismatch
  clf->fit(train.x, train.y);
  EXPECT_THROW(clf->predict(Eigen::MatrixXd::Zero(2, 4)), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Ml, EveryClassifier, ::testing::ValuesIn(classifier_names()),
                         [](const auto& info) { return info.param; });

TEST(ClassifierFactory, RejectsUnknownNamesAndForeignJson) {
  EXPECT_THROW(make_classifier("random_forest"), std::invalid_argument);
  const Data train = gaussian_classes({0, 1}, 40, 3, 3.0, 9);
  Lda lda;
  lda.fit(train.x, train.y);
  LinearSvm svm;
  EXPECT_THROW(svm.load_json(lda.to_json()), std::invalid_argument);
}

TEST(Svc, SvcLinearKeepsItsKernelThroughJson) {
  const Data train = gaussian_classes({0, 1}, 60, 3, 2.0, 10);
  Svc svc(SvcParams{.kernel = SvcKernel::kLinear});
  svc.fit(train.x, train.y);
  const auto loaded = load_classifier(svc.to_json());
  const auto* as_svc = dynamic_cast<const Svc*>(loaded.get());
  ASSERT_NE(as_svc, nullptr);
  EXPECT_EQ(as_svc->params().kernel, SvcKernel::kLinear);
}

TEST(Svc, GammaScaleIsOneOverFeaturesTimesVariance) {
  const Data train = gaussian_classes({0, 1}, 80, 4, 2.0, 11);
  Svc svc;
  svc.fit(train.x, train.y);
  const double var = (train.x.array() - train.x.mean()).square().mean();
  EXPECT_DOUBLE_EQ(svc.gamma_used(), 1.0 / (4.0 * var));
}

TEST(Lda, SvdAndLsqrAgreeWithoutShrinkageOnBalancedData) {
  // With equal priors the n - K vs n covariance scaling only rescales the score.
  const Data train = gaussian_classes({0, 1}, 200, 4, 1.0, 12);
  const Data test = gaussian_classes({0, 1}, 300, 4, 1.0, 13);
  Lda svd;
  Lda lsqr(LdaParams{.solver = LdaSolver::kLsqr});
  svd.fit(train.x, train.y);
  lsqr.fit(train.x, train.y);
  EXPECT_EQ(svd.predict(test.x), lsqr.predict(test.x));
  EXPECT_THROW(Lda(LdaParams{.solver = LdaSolver::kSvd, .shrinkage = LdaShrinkage::kFixed}),
               std::invalid_argument);
}

TEST(Lda, LedoitWolfShrinkageIsAFraction) {
  const Data d = gaussian_classes({0, 1}, 30, 10, 1.0, 14);  // few samples: shrinkage matters
  const double s = ledoit_wolf_shrinkage(d.x);
  EXPECT_GT(s, 0.0);
  EXPECT_LE(s, 1.0);
  EXPECT_EQ(ledoit_wolf_shrinkage(d.x.leftCols(1)), 0.0);
}

// Issue 17: singular covariances in LDA. The documented design regularises rather than fails
// (lda.hpp, as sklearn): the svd solver cuts the rank at tol and takes a constant feature's zero
// spread as 1, lsqr takes the minimum-norm least-squares solution, shrinkage makes the
// covariance definite. On a constant feature, a duplicated feature and fewer samples than
// features each gives finite coefficients and decisions, and still separates the classes where
// the data do; what cannot be fitted at all is refused with its reason, never a NaN model.
TEST(Lda, SingularCovariancesGiveFiniteModelsOrAReason) {
  const std::vector<std::pair<std::string, LdaParams>> solvers{
      {"svd", LdaParams{}},
      {"lsqr", LdaParams{.solver = LdaSolver::kLsqr}},
      {"lsqr fixed shrinkage", LdaParams{.solver = LdaSolver::kLsqr, .shrinkage = LdaShrinkage::kFixed, .shrinkage_value = 0.2}},
      {"lsqr ledoit-wolf", LdaParams{.solver = LdaSolver::kLsqr, .shrinkage = LdaShrinkage::kLedoitWolf}}};
  const Data base = gaussian_classes({0, 1}, 80, 4, 3.0, 21);
  const Data base_test = gaussian_classes({0, 1}, 80, 4, 3.0, 22);
  Data constant = base, constant_test = base_test;  // a flat channel's feature
  constant.x.col(2).setConstant(5.0);
  constant_test.x.col(2).setConstant(5.0);
  Data duplicated = base, duplicated_test = base_test;  // the same feature twice
  duplicated.x.col(3) = duplicated.x.col(0);
  duplicated_test.x.col(3) = duplicated_test.x.col(0);
  const Data few = gaussian_classes({0, 1}, 6, 10, 3.0, 23);  // 6 samples, 10 features
  const Data few_test = gaussian_classes({0, 1}, 40, 10, 3.0, 24);
  struct Case {
    const char* name;
    const Data& train;
    const Data& test;
    double min_accuracy_percent;
  };
  for (const Case& c : {Case{"constant feature", constant, constant_test, 90.0}, Case{"duplicated feature", duplicated, duplicated_test, 90.0},
                        Case{"fewer samples than features", few, few_test, 0.0}}) {
    for (const auto& [name, params] : solvers) {
      SCOPED_TRACE(std::string(c.name) + ", " + name);
      Lda lda(params);
      ASSERT_NO_THROW(lda.fit(c.train.x, c.train.y));
      EXPECT_TRUE(lda.coef().allFinite());
      EXPECT_TRUE(lda.intercept().allFinite());
      EXPECT_TRUE(lda.decision_function(c.test.x).allFinite());
      EXPECT_GE(accuracy_percent(c.test.y, lda.predict(c.test.x)), c.min_accuracy_percent);
    }
  }
  // Nothing to fit: every feature constant (svd: no within-class scatter at all), or no more
  // samples than classes (svd). lsqr's minimum-norm solution of a zero covariance is zero
  // coefficients: the decision is the priors, finite.
  Data flat = base;
  flat.x.setConstant(1.0);
  const auto reason = [&](const LdaParams& p, const Data& d) {
    try {
      Lda(p).fit(d.x, d.y);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(reason(LdaParams{}, flat), "Lda: within-class scatter has rank 0");
  EXPECT_EQ(reason(LdaParams{}, Data{base.x.topRows(2), Labels{0, 1}}), "Lda: svd solver needs more samples than classes");
  Lda lsqr(LdaParams{.solver = LdaSolver::kLsqr});
  ASSERT_NO_THROW(lsqr.fit(flat.x, flat.y));
  EXPECT_TRUE(lsqr.coef().allFinite());
  EXPECT_TRUE(lsqr.decision_function(base_test.x).allFinite());
}

TEST(Mlp, SameSeedSameNetDifferentSeedDifferentNet) {
  const Data train = gaussian_classes({0, 1}, 100, 4, 2.0, 15);
  Mlp a(MlpParams{.seed = 7});
  Mlp b(MlpParams{.seed = 7});
  Mlp c(MlpParams{.seed = 8});
  a.fit(train.x, train.y);
  b.fit(train.x, train.y);
  c.fit(train.x, train.y);
  EXPECT_EQ(a.to_json().dump(), b.to_json().dump());
  EXPECT_NE(a.to_json()["model"].dump(), c.to_json()["model"].dump());
  ASSERT_EQ(a.loss_curve().size(), 500u);
  EXPECT_LT(a.loss_curve().back(), 0.5 * a.loss_curve().front());
}

TEST(Mlp, GradientDescentWithLogisticUnitsAlsoLearns) {
  const Data train = gaussian_classes({0, 1}, 200, 4, 4.0, 16);
  const Data test = gaussian_classes({0, 1}, 200, 4, 4.0, 17);
  Mlp m(MlpParams{.activation = MlpActivation::kLogistic,
                  .optimizer = MlpOptimizer::kGradientDescent,
                  .learning_rate = 0.5,
                  .epochs = 1000});
  m.fit(train.x, train.y);
  EXPECT_GE(accuracy_percent(test.y, m.predict(test.x)), 95.0);
  EXPECT_LT(m.loss_curve().back(), m.loss_curve().front());
}

TEST(StandardScaler, ZScoresAndHandlesConstantColumns) {
  Data d = gaussian_classes({0, 1}, 50, 3, 2.0, 18);
  d.x.col(2).setConstant(5.0);
  StandardScaler s;
  const Eigen::MatrixXd z = s.fit_transform(d.x);
  EXPECT_NEAR(z.col(0).mean(), 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(z.col(0).array().square().mean()), 1.0, 1e-12);
  EXPECT_TRUE((z.col(2).array() == 0.0).all());
  EXPECT_EQ(s.scale()(2), 1.0);
  EXPECT_TRUE(s.inverse_transform(z).isApprox(d.x, 1e-12));
  const StandardScaler r = StandardScaler::from_json(nlohmann::json::parse(s.to_json().dump()));
  EXPECT_TRUE((r.transform(d.x).array() == z.array()).all());
}

TEST(Knn, VoteTiesGoToTheLowestLabelAndDistanceTiesToTheEarlierSample) {
  // Four training points at the same distance from the query; k = 2 takes the first two in
  // training order (labels 9 and 3): one vote each, so the lowest label (3) wins.
  Eigen::MatrixXd x(4, 1);
  x << 1.0, -1.0, 1.0, -1.0;
  const Labels y = {9, 3, 3, 9};
  Knn two(KnnParams{.k = 2});
  two.fit(x, y);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Zero(1, 1);
  EXPECT_EQ(two.predict(q), (Labels{3}));
  EXPECT_EQ(two.decision_function(q)(0, 0), 0.0);
}

}  // namespace
}  // namespace bcisim::ml
