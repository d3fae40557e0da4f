#include "engine/run/bhattacharyya/training_features.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/run/bhattacharyya/decoder_options.hpp"
#include "engine/run/bhattacharyya/training_session.hpp"
#include "models/decoders/preprocessor.hpp"

namespace bcisim::run::bhattacharyya {
namespace {

using subject::Cue;
using subject::CueKind;
namespace dec = decoders::bhattacharyya;

std::int64_t sample_of(kernel::Time t, double fs_hz) { return static_cast<std::int64_t>(std::llround(t.seconds() * fs_hz)); }

Eigen::MatrixXd preprocess(const decoders::PreprocessSpec& spec, const Eigen::MatrixXd& recording, const std::vector<std::string>& channels,
                           double fs_hz, Filtering filtering) {
  if (filtering == Filtering::kZeroPhase) return decoders::preprocess_offline(spec, recording, channels, fs_hz);
  decoders::StreamPreprocessor stream(spec, channels, fs_hz);
  Eigen::MatrixXd out(stream.output_channels(), recording.cols());
  stream.process(recording, out);
  return out;
}

}  // namespace

TrainingFeatures training_features(const scenario::Scenario& sc, std::uint64_t index, Filtering filtering) {
  const auto& b = sc.bhattacharyya;
  const double fs_hz = static_cast<double>(sc.eeg.sampling_rate);
  const dec::MiTreeDecoderOptions options = to_tree_options(b.decoder, b.decoder.classifier);
  const dec::WaveletEnergyFeatures features(options.features);
  const std::int64_t window = std::llround(b.decoder.window * fs_hz);
  std::vector<Eigen::VectorXd> rows;
  TrainingFeatures f;
  auto add_windows = [&](const Eigen::MatrixXd& pre, kernel::Time from, const std::vector<double>& span, int label, int trial) {
    Eigen::MatrixXd w;
    const std::int64_t first = sample_of(from, fs_hz) + std::llround(span[0] * fs_hz);
    const std::int64_t end = sample_of(from, fs_hz) + std::llround(span[1] * fs_hz);
    for (std::int64_t start = first; start + window <= end; start += window) {
      if (!decoders::cut_epoch(pre, start, window, w)) break;
      rows.push_back(features.compute(w));
      f.label.push_back(label);
      f.trial.push_back(trial);
    }
  };
  for (int s = 0; s < b.protocol.sessions; ++s) {
    const TrainingRecording rec = record_training_session(sc, index, s);
    const Eigen::MatrixXd pre = preprocess(options.preprocess, rec.data, sc.eeg.channels, fs_hz, filtering);
    for (const Cue& c : rec.session.cues) {
      const int trial = s * static_cast<int>(b.protocol.trials_per_session) + c.repetition;
      if (c.kind == CueKind::kRest) add_windows(pre, c.onset, b.offline.rest_span, dec::kNoMovement, trial);
      if (c.kind == CueKind::kMotorImagery) {
        add_windows(pre, c.onset, b.offline.imagery_span, movement_label(c), trial);
        f.trial_movement.push_back(movement_label(c));
      }
    }
  }
  f.x.resize(static_cast<Eigen::Index>(rows.size()), features.size(static_cast<int>(b.decoder.channels.size())));
  for (std::size_t i = 0; i < rows.size(); ++i) f.x.row(static_cast<Eigen::Index>(i)) = rows[i].transpose();
  return f;
}

void refuse_non_finite(const TrainingFeatures& f) {
  for (Eigen::Index i = 0; i < f.x.rows(); ++i) {
    for (Eigen::Index j = 0; j < f.x.cols(); ++j) {
      if (!std::isfinite(f.x(i, j))) {
        throw std::invalid_argument("non-finite feature " + std::to_string(j) + " of window " + std::to_string(i) + " (trial " +
                                    std::to_string(f.trial.at(static_cast<std::size_t>(i))) + ")");
      }
    }
  }
}

}  // namespace bcisim::run::bhattacharyya
