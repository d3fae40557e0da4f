// PSO feature selection of paper 1, eq. (5)-(8): distance sums against a brute-force O(n^2)
// evaluation, recovery of the informative features, the trivial single-feature optimum, and
// agreement with the exact (Dinkelbach) optimum.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/kernel/random.hpp"
#include "models/ml/pso_feature_selection.hpp"

namespace bcisim::ml {
namespace {

using kernel::RandomStream;

struct Data {
  Eigen::MatrixXd x;
  Labels y;
};

// d features, the first `informative` shifted by +-shift between the two classes, the rest
// pure noise; then columns permuted so that the informative ones are not simply 0..k-1.
Data informative_problem(int n, int d, const std::vector<int>& informative, double shift,
                         std::uint64_t seed) {
  RandomStream rng = RandomStream::from_seed(seed);
  Data out{Eigen::MatrixXd(n, d), Labels(static_cast<std::size_t>(n))};
  for (int i = 0; i < n; ++i) {
    const int c = i % 2;
    out.y[static_cast<std::size_t>(i)] = c == 0 ? 11 : 42;
    for (int f = 0; f < d; ++f) out.x(i, f) = rng.normal();
    for (int f : informative) out.x(i, f) += c == 0 ? -shift : shift;
  }
  return out;
}

TEST(PsoFeatureSelection, DistanceSumsMatchBruteForce) {
  RandomStream rng = RandomStream::from_seed(3);
  const int n = 23;
  const int d = 4;
  Eigen::MatrixXd x(n, d);
  Labels y(n);
  for (int i = 0; i < n; ++i) {
    y[static_cast<std::size_t>(i)] = static_cast<int>(rng.uniform_index(3));
    for (int f = 0; f < d; ++f) x(i, f) = rng.normal();
  }
  const FeatureDistanceSums s = feature_distance_sums(x, y);
  for (int f = 0; f < d; ++f) {
    double intra = 0.0;
    double inter = 0.0;
    for (int k = 0; k < n; ++k) {
      for (int l = k + 1; l < n; ++l) {
        const double dist = std::abs(x(k, f) - x(l, f));
        (y[static_cast<std::size_t>(k)] == y[static_cast<std::size_t>(l)] ? intra : inter) += dist;
      }
    }
    EXPECT_NEAR(s.intra(f), intra, 1e-10 * intra);
    EXPECT_NEAR(s.inter(f), inter, 1e-10 * inter);
  }
  // eq. (8) for a mask.
  const std::vector<bool> mask = {true, false, true, false};
  EXPECT_DOUBLE_EQ(pso_objective(s, mask, 1e-6),
                   (s.intra(0) + s.intra(2)) / (1e-6 + s.inter(0) + s.inter(2)));
  EXPECT_EQ(pso_objective(s, std::vector<bool>(4, false), 1e-6),
            std::numeric_limits<double>::infinity());
}

TEST(PsoFeatureSelection, FindsTheFiveInformativeFeaturesOutOfFifty) {
  const std::vector<int> informative = {3, 17, 22, 38, 46};
  const Data data = informative_problem(200, 50, informative, 1.0, 5);
  PsoParams params;
  params.min_features = 5;
  params.max_features = 5;
  RandomStream rng = RandomStream::from_seed(99);
  const PsoResult r = pso_select_features(data.x, data.y, params, rng);
  EXPECT_EQ(r.selected, informative);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  const PsoResult exact = exact_fixed_count_optimum(sums, 5, 5, params.delta);
  EXPECT_EQ(exact.selected, informative);
  EXPECT_DOUBLE_EQ(r.objective, exact.objective);
  EXPECT_EQ(r.evaluations, static_cast<long>(params.particles) * (params.iterations + 1));
  ASSERT_EQ(r.best_history.size(), static_cast<std::size_t>(params.iterations + 1));
  for (std::size_t i = 1; i < r.best_history.size(); ++i) {
    EXPECT_LE(r.best_history[i], r.best_history[i - 1]);
  }
}

TEST(PsoFeatureSelection, UnconstrainedOptimumIsTheSingleBestFeature) {
  // The mediant inequality: sum A / sum B >= min A_i / B_i, so eq. (8) alone selects one feature.
  const Data data = informative_problem(200, 50, {3, 17, 22, 38, 46}, 1.0, 6);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  Eigen::Index best = 0;
  (sums.intra.array() / sums.inter.array()).minCoeff(&best);
  const PsoResult exact = exact_fixed_count_optimum(sums, 1, 50, 1e-6);
  EXPECT_EQ(exact.selected, (std::vector<int>{static_cast<int>(best)}));
  // The swarm on the unguarded objective (the paper's defaults) is a poor search: it ends on a
  // larger subset above the optimum. Only feasibility and the bound are asserted.
  RandomStream rng = RandomStream::from_seed(1);
  const PsoResult r = pso_select_features(sums, PsoParams{}, rng);
  EXPECT_FALSE(r.selected.empty());
  EXPECT_GE(r.objective, exact.objective);
}

TEST(PsoFeatureSelection, RangeOptimumHasTheMinimumCount) {
  const Data data = informative_problem(150, 40, {0, 5, 9, 13, 21, 30, 33}, 0.6, 7);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  const PsoResult exact = exact_fixed_count_optimum(sums, 4, 10, 1e-6);
  EXPECT_EQ(exact.selected.size(), 4u);
  EXPECT_DOUBLE_EQ(exact.objective, exact_fixed_count_optimum(sums, 4, 4, 1e-6).objective);
  PsoParams params;
  params.min_features = 4;
  params.max_features = 10;
  RandomStream rng = RandomStream::from_seed(2);
  const PsoResult r = pso_select_features(sums, params, rng);
  EXPECT_GE(r.selected.size(), 4u);
  EXPECT_LE(r.selected.size(), 10u);
  EXPECT_GE(r.objective, exact.objective);
  // With the recommended fixed count the swarm reaches the exact optimum.
  RandomStream rng2 = RandomStream::from_seed(2);
  const PsoResult fixed = pso_select_features(sums, PsoParams{}.fixed_count(4), rng2);
  EXPECT_EQ(fixed.selected, exact.selected);
}

TEST(PsoFeatureSelection, FixedCountReachesTheOptimumForEverySeed) {
  const Data data = informative_problem(200, 50, {3, 17, 22, 38, 46}, 0.8, 10);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  const PsoResult exact = exact_fixed_count_optimum(sums, 5, 5, 1e-6);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    RandomStream rng = RandomStream::from_seed(seed);
    const PsoResult r = pso_select_features(sums, PsoParams{}.fixed_count(5), rng);
    EXPECT_EQ(r.selected, exact.selected) << "seed " << seed;
  }
}

TEST(PsoFeatureSelection, ThresholdEncodingIsFeasibleAndBounded) {
  const Data data = informative_problem(100, 30, {1, 2, 3}, 0.8, 11);
  const FeatureDistanceSums sums = feature_distance_sums(data.x, data.y);
  PsoParams params = PsoParams{}.fixed_count(3);
  params.encoding = PsoEncoding::kThreshold;
  RandomStream rng = RandomStream::from_seed(3);
  const PsoResult r = pso_select_features(sums, params, rng);
  EXPECT_EQ(r.selected.size(), 3u);
  EXPECT_GE(r.objective, exact_fixed_count_optimum(sums, 3, 3, 1e-6).objective);
}

TEST(PsoFeatureSelection, SameStreamSameResult) {
  const Data data = informative_problem(100, 30, {1, 2, 3}, 0.5, 8);
  PsoParams params;
  params.min_features = 3;
  params.max_features = 6;
  params.iterations = 20;
  RandomStream a = RandomStream::from_seed(5);
  RandomStream b = RandomStream::from_seed(5);
  const PsoResult ra = pso_select_features(data.x, data.y, params, a);
  const PsoResult rb = pso_select_features(data.x, data.y, params, b);
  EXPECT_EQ(ra.selected, rb.selected);
  EXPECT_EQ(ra.best_history, rb.best_history);
  const std::uint64_t next_a = a.next_u64();
  const std::uint64_t next_b = b.next_u64();
  EXPECT_EQ(next_a, next_b);  // both streams were advanced alike
}

TEST(PsoFeatureSelection, RejectsBadRanges) {
  const Data data = informative_problem(20, 5, {1}, 0.5, 9);
  RandomStream rng = RandomStream::from_seed(1);
  PsoParams params;
  params.min_features = 4;
  params.max_features = 3;
  EXPECT_THROW(pso_select_features(data.x, data.y, params, rng), std::invalid_argument);
  params.min_features = 1;
  params.max_features = 6;
  EXPECT_THROW(pso_select_features(data.x, data.y, params, rng), std::invalid_argument);
}

}  // namespace
}  // namespace bcisim::ml

TEST(PsoParamsJson, RoundTripsEveryField) {
  bcisim::ml::PsoParams p;
  p.encoding = bcisim::ml::PsoEncoding::kThreshold;
  p.particles = 17;
  p.iterations = 33;
  p.inertia = 0.7298;
  p.c1 = 1.4962;
  p.c2 = 1.5;
  p.v_max = 3.0;
  p.delta = 1e-7;
  p.fixed_count(12);
  const bcisim::ml::PsoParams q = bcisim::ml::pso_params_from_json(bcisim::ml::to_json(p));
  EXPECT_EQ(q.encoding, p.encoding);
  EXPECT_EQ(q.particles, 17);
  EXPECT_EQ(q.iterations, 33);
  EXPECT_EQ(q.inertia, 0.7298);
  EXPECT_EQ(q.c1, 1.4962);
  EXPECT_EQ(q.c2, 1.5);
  EXPECT_EQ(q.v_max, 3.0);
  EXPECT_EQ(q.delta, 1e-7);
  EXPECT_EQ(q.min_features, 12);
  EXPECT_EQ(q.max_features, 12);
}
