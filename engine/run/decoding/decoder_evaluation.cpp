#include "engine/run/decoding/decoder_evaluation.hpp"

#include <cmath>
#include <stdexcept>

#include "models/ml/classification_metrics.hpp"
#include "models/ml/data_split.hpp"

namespace bcisim::run {
namespace {

EvaluationResult evaluate_folds(const DecoderFactory& make, const std::vector<decoders::Epoch>& epochs,
                                const std::vector<std::vector<int>>& test_folds, kernel::RandomStream& rng) {
  EvaluationResult r;
  for (const std::vector<int>& test : test_folds) {
    if (test.empty()) continue;
    std::vector<bool> is_test(epochs.size(), false);
    for (int i : test) is_test[static_cast<std::size_t>(i)] = true;
    std::vector<decoders::Epoch> train;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      if (!is_test[i]) train.push_back(epochs[i]);
    }
    std::unique_ptr<decoders::Decoder> decoder = make();
    decoder->calibrate(train, rng);
    int right = 0;
    for (int i : test) {
      const decoders::Epoch& e = epochs[static_cast<std::size_t>(i)];
      const int label = decoder->decode(e.data).label;
      r.truth.push_back(e.label);
      r.predicted.push_back(label);
      right += label == e.label;
    }
    r.fold_ca_percent.push_back(100.0 * right / static_cast<double>(test.size()));
  }
  if (r.truth.empty()) throw std::invalid_argument("evaluation: no test epochs");
  r.ca_percent = ml::accuracy_percent(r.truth, r.predicted);
  r.kappa = ml::cohen_kappa(r.truth, r.predicted);
  int present = 0, detected_present = 0, absent = 0, detected_absent = 0;
  for (std::size_t i = 0; i < r.truth.size(); ++i) {
    if (r.truth[i] != 0) {
      ++present;
      detected_present += r.predicted[i] != 0;
    } else {
      ++absent;
      detected_absent += r.predicted[i] != 0;
    }
  }
  r.tpr = present > 0 ? detected_present / static_cast<double>(present) : 0.0;
  r.fpr = absent > 0 ? detected_absent / static_cast<double>(absent) : 0.0;
  double mean = 0.0;
  for (double ca : r.fold_ca_percent) mean += ca;
  mean /= static_cast<double>(r.fold_ca_percent.size());
  double var = 0.0;
  for (double ca : r.fold_ca_percent) var += (ca - mean) * (ca - mean);
  r.ca_fold_mean = mean;
  r.ca_fold_sd = r.fold_ca_percent.size() > 1 ? std::sqrt(var / static_cast<double>(r.fold_ca_percent.size() - 1)) : 0.0;
  return r;
}

}  // namespace

int instance_of(int repetition, int instances, int repetitions) {
  return static_cast<int>((static_cast<long long>(repetition) * instances) / repetitions);
}

EvaluationResult evaluate_by_instances(const DecoderFactory& make, const std::vector<decoders::Epoch>& epochs, int instances,
                                       int repetitions, kernel::RandomStream& rng) {
  if (instances < 2 || repetitions < instances) throw std::invalid_argument("evaluation: need at least 2 instances and as many repetitions");
  std::vector<std::vector<int>> folds(static_cast<std::size_t>(instances));
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    folds[static_cast<std::size_t>(instance_of(epochs[i].group, instances, repetitions))].push_back(static_cast<int>(i));
  }
  return evaluate_folds(make, epochs, folds, rng);
}

EvaluationResult evaluate_k_fold(const DecoderFactory& make, const std::vector<decoders::Epoch>& epochs, int folds,
                                 kernel::RandomStream& rng) {
  ml::Labels y;
  for (const auto& e : epochs) y.push_back(e.label);
  std::vector<std::vector<int>> tests;
  for (const ml::Split& s : ml::stratified_k_fold(y, folds, rng)) tests.push_back(s.test);
  return evaluate_folds(make, epochs, tests, rng);
}

}  // namespace bcisim::run
