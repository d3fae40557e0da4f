#include "models/ml/data_split.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace bcisim::ml {

void fisher_yates_shuffle(std::vector<int>& v, kernel::RandomStream& rng) {
  for (std::size_t i = v.size(); i > 1; --i) {
    const auto j = static_cast<std::size_t>(rng.uniform_index(i));
    std::swap(v[i - 1], v[j]);
  }
}

std::vector<Split> stratified_k_fold(const Labels& y, int k, kernel::RandomStream& rng) {
  if (k < 2 || static_cast<std::size_t>(k) > y.size()) {
    throw std::invalid_argument("stratified_k_fold: need 2 <= k <= n");
  }
  const EncodedLabels enc = encode_labels(y);
  std::vector<std::vector<int>> members(enc.classes.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    members[static_cast<std::size_t>(enc.index[i])].push_back(static_cast<int>(i));
  }
  std::vector<int> fold_of(y.size(), 0);
  int next = 0;
  for (auto& m : members) {
    fisher_yates_shuffle(m, rng);
    for (int i : m) {
      fold_of[static_cast<std::size_t>(i)] = next;
      next = (next + 1) % k;
    }
  }
  std::vector<Split> folds(static_cast<std::size_t>(k));
  for (std::size_t i = 0; i < y.size(); ++i) {
    for (int f = 0; f < k; ++f) {
      auto& s = folds[static_cast<std::size_t>(f)];
      (fold_of[i] == f ? s.test : s.train).push_back(static_cast<int>(i));
    }
  }
  return folds;
}

Split random_split(int n, double test_fraction, kernel::RandomStream& rng) {
  if (n < 2 || !(test_fraction > 0.0 && test_fraction < 1.0)) {
    throw std::invalid_argument("random_split: need n >= 2 and 0 < test_fraction < 1");
  }
  const int n_test = std::clamp(static_cast<int>(std::lround(n * test_fraction)), 1, n - 1);
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  fisher_yates_shuffle(idx, rng);
  Split s;
  s.test.assign(idx.begin(), idx.begin() + n_test);
  s.train.assign(idx.begin() + n_test, idx.end());
  std::sort(s.test.begin(), s.test.end());
  std::sort(s.train.begin(), s.train.end());
  return s;
}

Split stratified_random_split(const Labels& y, double test_fraction, kernel::RandomStream& rng) {
  if (y.size() < 2 || !(test_fraction > 0.0 && test_fraction < 1.0)) {
    throw std::invalid_argument("stratified_random_split: need n >= 2, 0 < test_fraction < 1");
  }
  const EncodedLabels enc = encode_labels(y);
  std::vector<std::vector<int>> members(enc.classes.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    members[static_cast<std::size_t>(enc.index[i])].push_back(static_cast<int>(i));
  }
  Split s;
  for (auto& m : members) {
    fisher_yates_shuffle(m, rng);
    const int nc = static_cast<int>(m.size());
    const int n_test = std::clamp(static_cast<int>(std::lround(nc * test_fraction)), 0,
                                  std::max(0, nc - 1));
    s.test.insert(s.test.end(), m.begin(), m.begin() + n_test);
    s.train.insert(s.train.end(), m.begin() + n_test, m.end());
  }
  if (s.test.empty()) {  // every class too small: move one training sample to the test side
    s.test.push_back(s.train.back());
    s.train.pop_back();
  }
  std::sort(s.test.begin(), s.test.end());
  std::sort(s.train.begin(), s.train.end());
  return s;
}

std::vector<Split> repeated_random_split(int n, double test_fraction, int repetitions,
                                         kernel::RandomStream& rng) {
  if (repetitions < 1) throw std::invalid_argument("repeated_random_split: repetitions >= 1");
  std::vector<Split> out;
  out.reserve(static_cast<std::size_t>(repetitions));
  for (int r = 0; r < repetitions; ++r) out.push_back(random_split(n, test_fraction, rng));
  return out;
}

Eigen::MatrixXd take_rows(const Eigen::MatrixXd& x, const std::vector<int>& indices) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(indices.size()), x.cols());
  for (std::size_t r = 0; r < indices.size(); ++r) {
    out.row(static_cast<Eigen::Index>(r)) = x.row(indices[r]);
  }
  return out;
}

Labels take(const Labels& y, const std::vector<int>& indices) {
  Labels out;
  out.reserve(indices.size());
  for (int i : indices) out.push_back(y.at(static_cast<std::size_t>(i)));
  return out;
}

}  // namespace bcisim::ml
