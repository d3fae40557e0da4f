#pragma once
// One subject's training sessions (Section 3.2) as the decoder's feature vectors: every trial's
// imagery windows (offline.imagery_span after the instruction, labelled 1..6 with the movement)
// and blank-screen windows (offline.rest_span after the trial's onset, label 0), decoder.window
// long, after the decoder's CAR and band-pass. Shared by the offline evaluation (zero-phase
// filtering, as every bcisim offline evaluation) and the online experiment's calibration (causal
// filtering, as the online decoder sees its windows).
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "engine/scenario/scenario_config.hpp"
#include "models/ml/classifier.hpp"

namespace bcisim::run::bhattacharyya {

enum class Filtering { kZeroPhase, kCausal };

struct TrainingFeatures {
  Eigen::MatrixXd x;          // windows x features
  ml::Labels label;           // per window: 0 no movement, 1..6 the movement
  std::vector<int> trial;     // per window: the trial (0 .. sessions x trials - 1)
  ml::Labels trial_movement;  // per trial: its movement label
};

TrainingFeatures training_features(const scenario::Scenario& scenario, std::uint64_t index, Filtering filtering);

// Throws std::invalid_argument naming the first NaN or infinity ("non-finite feature j of window
// i (trial t)") (issue 17): the classifiers would take it in without a word (a NaN distance, a
// NaN likelihood) and give the subject an accuracy or a decoder of nothing.
void refuse_non_finite(const TrainingFeatures& features);

}  // namespace bcisim::run::bhattacharyya
