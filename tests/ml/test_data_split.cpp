// Deterministic data splits: stratified k-fold and the paper's random split (Section V.E,
// "7 instances, 6 for training and 1 for testing").
#include <algorithm>
#include <numeric>

#include <gtest/gtest.h>

#include "engine/kernel/random.hpp"
#include "models/ml/data_split.hpp"

namespace bcisim::ml {
namespace {

using kernel::RandomStream;

Labels imbalanced_labels() {
  Labels y;
  for (int i = 0; i < 37; ++i) y.push_back(i % 3 == 0 ? 5 : (i % 3 == 1 ? -2 : 8));
  for (int i = 0; i < 11; ++i) y.push_back(5);
  return y;
}

TEST(DataSplit, FisherYatesIsAPermutationAndReproducible) {
  std::vector<int> a(100);
  std::iota(a.begin(), a.end(), 0);
  std::vector<int> b = a;
  RandomStream ra = RandomStream::from_seed(4);
  RandomStream rb = RandomStream::from_seed(4);
  fisher_yates_shuffle(a, ra);
  fisher_yates_shuffle(b, rb);
  EXPECT_EQ(a, b);
  std::vector<int> sorted = a;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
  EXPECT_FALSE(std::is_sorted(a.begin(), a.end()));
}

TEST(DataSplit, StratifiedKFoldPartitionsAndBalances) {
  const Labels y = imbalanced_labels();
  RandomStream rng = RandomStream::from_seed(11);
  const auto folds = stratified_k_fold(y, 10, rng);
  ASSERT_EQ(folds.size(), 10u);
  std::vector<int> seen(y.size(), 0);
  std::size_t min_size = y.size();
  std::size_t max_size = 0;
  for (const Split& f : folds) {
    EXPECT_EQ(f.train.size() + f.test.size(), y.size());
    EXPECT_TRUE(std::is_sorted(f.test.begin(), f.test.end()));
    for (int i : f.test) ++seen[static_cast<std::size_t>(i)];
    min_size = std::min(min_size, f.test.size());
    max_size = std::max(max_size, f.test.size());
    // Per class, the number in each test fold differs by at most one from the ideal share.
    for (int label : {5, -2, 8}) {
      const auto n_class = std::count(y.begin(), y.end(), label);
      const auto in_fold = std::count_if(f.test.begin(), f.test.end(), [&](int i) {
        return y[static_cast<std::size_t>(i)] == label;
      });
      EXPECT_LE(std::abs(static_cast<double>(in_fold) - n_class / 10.0), 1.0);
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  EXPECT_LE(max_size - min_size, 1u);
  RandomStream again = RandomStream::from_seed(11);
  const auto folds2 = stratified_k_fold(y, 10, again);
  for (std::size_t f = 0; f < folds.size(); ++f) EXPECT_EQ(folds[f].test, folds2[f].test);
}

TEST(DataSplit, PaperSplitSevenInstancesSixTrainOneTest) {
  RandomStream rng = RandomStream::from_seed(7);
  const auto splits = repeated_random_split(7, 1.0 / 7.0, 20, rng);
  ASSERT_EQ(splits.size(), 20u);
  std::vector<int> test_counts(7, 0);
  for (const Split& s : splits) {
    ASSERT_EQ(s.train.size(), 6u);
    ASSERT_EQ(s.test.size(), 1u);
    EXPECT_EQ(std::count(s.train.begin(), s.train.end(), s.test.front()), 0);
    ++test_counts[static_cast<std::size_t>(s.test.front())];
  }
  // Fresh draws: more than one instance is held out over 20 repetitions.
  EXPECT_GT(std::count_if(test_counts.begin(), test_counts.end(), [](int c) { return c > 0; }), 1);
}

TEST(DataSplit, StratifiedRandomSplitKeepsEveryClassInTraining) {
  const Labels y = imbalanced_labels();
  RandomStream rng = RandomStream::from_seed(3);
  const Split s = stratified_random_split(y, 0.25, rng);
  EXPECT_EQ(s.train.size() + s.test.size(), y.size());
  for (int label : {5, -2, 8}) {
    const auto in_test = std::count_if(s.test.begin(), s.test.end(), [&](int i) {
      return y[static_cast<std::size_t>(i)] == label;
    });
    const auto n_class = std::count(y.begin(), y.end(), label);
    EXPECT_NEAR(static_cast<double>(in_test), 0.25 * n_class, 0.5 + 1e-12);
  }
  const Labels yt = take(y, s.test);
  EXPECT_EQ(yt.size(), s.test.size());
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(y.size()), 2);
  const Eigen::MatrixXd xt = take_rows(x, s.test);
  EXPECT_EQ(xt.row(0), x.row(s.test.front()));
}

TEST(DataSplit, RejectsBadArguments) {
  RandomStream rng = RandomStream::from_seed(1);
  EXPECT_THROW(stratified_k_fold({0, 1}, 3, rng), std::invalid_argument);
  EXPECT_THROW(random_split(7, 0.0, rng), std::invalid_argument);
  EXPECT_THROW(repeated_random_split(7, 0.5, 0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace bcisim::ml
