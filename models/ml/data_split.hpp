#pragma once
// Train/test splits, deterministic through a kernel RandomStream (shuffles are Fisher-Yates with
// RandomStream::uniform_index; no std::shuffle).
//   * stratified_k_fold: each class's samples are shuffled and dealt round-robin to the folds,
//     the dealing continuing from class to class, so that fold sizes differ by at most one and
//     class proportions are kept (the idea of sklearn's StratifiedKFold; the assignment is ours).
//   * random_split / repeated_random_split: a test fraction drawn at random, optionally
//     stratified. Paper 1, Section V.E: "7 instances, 6 for training, 1 for testing" is
//     test_fraction = 1/7 of the instances; repeated_random_split repeats it with fresh draws.
#include <cstdint>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/ml/classifier.hpp"

namespace bcisim::ml {

struct Split {
  std::vector<int> train;  // ascending sample indices
  std::vector<int> test;   // ascending sample indices
};

void fisher_yates_shuffle(std::vector<int>& v, kernel::RandomStream& rng);

std::vector<Split> stratified_k_fold(const Labels& y, int k, kernel::RandomStream& rng);
// n_test = round(n * test_fraction), clamped to [1, n - 1]. Stratified: per class
// round(n_c * test_fraction), clamped to [0, n_c - 1], and at least one test sample overall.
Split random_split(int n, double test_fraction, kernel::RandomStream& rng);
Split stratified_random_split(const Labels& y, double test_fraction, kernel::RandomStream& rng);
std::vector<Split> repeated_random_split(int n, double test_fraction, int repetitions,
                                         kernel::RandomStream& rng);

// Rows of x / entries of y selected by indices.
Eigen::MatrixXd take_rows(const Eigen::MatrixXd& x, const std::vector<int>& indices);
Labels take(const Labels& y, const std::vector<int>& indices);

}  // namespace bcisim::ml
