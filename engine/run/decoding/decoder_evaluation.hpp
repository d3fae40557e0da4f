#pragma once
// Offline evaluation of a decoder on labelled calibration epochs (Rakshit 2020, Section V.E).
//
// Split by instance (the paper's "7 instances, 6 for training, 1 for testing"): bcisim maps an
// instance onto a block of consecutive calibration repetitions (the 60 repetitions form 7 blocks
// of 8-9), every epoch of a repetition stays in its block, and each block is the test set once
// (7 folds; CA mean +- SD over the folds, like Table V). Keeping a repetition's epochs together
// matters: epochs of one gaze or one imagery period are not independent.
// Also a stratified k-fold split over epochs (10 folds) for comparison.
//
// Metrics over the pooled test predictions of all folds: CA (percent, all classes), Cohen's
// kappa (all classes), and detection rates: TPR = P(decision != 0 | signal present), FPR =
// P(decision != 0 | signal absent) (the paper's "positive instances" are those with the signal).
#include <functional>
#include <memory>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/decoder.hpp"
#include "models/ml/classifier.hpp"

namespace bcisim::run {

using DecoderFactory = std::function<std::unique_ptr<decoders::Decoder>()>;

struct EvaluationResult {
  std::vector<double> fold_ca_percent;
  double ca_percent = 0.0;     // over the pooled test predictions
  double ca_fold_mean = 0.0;
  double ca_fold_sd = 0.0;
  double kappa = 0.0;
  double tpr = 0.0;
  double fpr = 0.0;
  ml::Labels truth, predicted;
};

// Instance (block-of-repetitions) cross-validation; `repetitions` is the number of calibration
// repetitions (groups 0 .. repetitions-1).
EvaluationResult evaluate_by_instances(const DecoderFactory& make, const std::vector<decoders::Epoch>& epochs, int instances,
                                       int repetitions, kernel::RandomStream& rng);
// Stratified k-fold over epochs.
EvaluationResult evaluate_k_fold(const DecoderFactory& make, const std::vector<decoders::Epoch>& epochs, int folds,
                                 kernel::RandomStream& rng);

// The instance (0 .. instances-1) of a repetition: contiguous blocks.
int instance_of(int repetition, int instances, int repetitions);

}  // namespace bcisim::run
