#pragma once
// Applies a decoder's PreprocessSpec (decoder.hpp) to a continuous recording.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "models/decoders/decoder.hpp"
#include "models/dsp/sos.hpp"
#include "models/dsp/sos_filter.hpp"

namespace bcisim::decoders {

// The 6th-order elliptic band-pass of a spec at fs_hz.
dsp::Sos design_band(const PreprocessSpec& spec, double fs_hz);

// Row indices of spec.channels in recorded_channels; throws std::invalid_argument naming a
// channel the recording lacks.
std::vector<int> channel_rows(const PreprocessSpec& spec, const std::vector<std::string>& recorded_channels);

// Offline: CAR over every recorded channel, zero-phase band-pass (sosfiltfilt) of the whole
// recording, then the spec's channels. recording: recorded channels x samples, uV.
Eigen::MatrixXd preprocess_offline(const PreprocessSpec& spec, const Eigen::MatrixXd& recording,
                                   const std::vector<std::string>& recorded_channels, double fs_hz);

// Online: the same chain with a causal, stateful filter, block by block.
class StreamPreprocessor {
 public:
  StreamPreprocessor(const PreprocessSpec& spec, const std::vector<std::string>& recorded_channels, double fs_hz);
  // block: recorded channels x n; out: spec channels x n.
  void process(const Eigen::Ref<const Eigen::MatrixXd>& block, Eigen::Ref<Eigen::MatrixXd> out);
  int output_channels() const { return static_cast<int>(rows_.size()); }

 private:
  PreprocessSpec spec_;
  std::vector<int> rows_;
  dsp::SosFilter filter_;
  Eigen::MatrixXd scratch_;
};

// Cuts an epoch [start, start + length) from a preprocessed recording (columns = samples).
// Returns false if it does not fit.
bool cut_epoch(const Eigen::MatrixXd& preprocessed, std::int64_t start, std::int64_t length, Eigen::MatrixXd& out);

}  // namespace bcisim::decoders
