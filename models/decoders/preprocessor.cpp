#include "models/decoders/preprocessor.hpp"

#include <stdexcept>

#include "models/dsp/common_average_reference.hpp"
#include "models/dsp/sos_filtfilt.hpp"

namespace bcisim::decoders {

dsp::Sos design_band(const PreprocessSpec& spec, double fs_hz) {
  return dsp::design_ellip(spec.order_n, spec.passband_ripple_db, spec.stopband_attenuation_db, spec.band, fs_hz);
}

std::vector<int> channel_rows(const PreprocessSpec& spec, const std::vector<std::string>& recorded) {
  std::vector<int> rows;
  for (const std::string& name : spec.channels) {
    int found = -1;
    for (std::size_t i = 0; i < recorded.size(); ++i) {
      if (recorded[i] == name) found = static_cast<int>(i);
    }
    if (found < 0) throw std::invalid_argument("decoder needs channel " + name + ", which the recording does not have");
    rows.push_back(found);
  }
  return rows;
}

Eigen::MatrixXd preprocess_offline(const PreprocessSpec& spec, const Eigen::MatrixXd& recording,
                                   const std::vector<std::string>& recorded_channels, double fs_hz) {
  const std::vector<int> rows = channel_rows(spec, recorded_channels);
  Eigen::MatrixXd referenced = recording;
  if (spec.common_average_reference) dsp::common_average_reference(referenced);
  Eigen::MatrixXd selected(static_cast<Eigen::Index>(rows.size()), recording.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) selected.row(static_cast<Eigen::Index>(i)) = referenced.row(rows[i]);
  return dsp::sosfiltfilt_rows(design_band(spec, fs_hz), selected);
}

StreamPreprocessor::StreamPreprocessor(const PreprocessSpec& spec, const std::vector<std::string>& recorded_channels, double fs_hz)
    : spec_(spec),
      rows_(channel_rows(spec, recorded_channels)),
      filter_(design_band(spec, fs_hz), static_cast<int>(rows_.size())) {}

void StreamPreprocessor::process(const Eigen::Ref<const Eigen::MatrixXd>& block, Eigen::Ref<Eigen::MatrixXd> out) {
  if (scratch_.rows() != block.rows() || scratch_.cols() < block.cols()) scratch_.resize(block.rows(), block.cols());
  auto referenced = scratch_.leftCols(block.cols());
  referenced = block;
  if (spec_.common_average_reference) dsp::common_average_reference(referenced);
  for (std::size_t i = 0; i < rows_.size(); ++i) out.row(static_cast<Eigen::Index>(i)).head(block.cols()) = referenced.row(rows_[i]);
  filter_.process_in_place(out.leftCols(block.cols()));
}

bool cut_epoch(const Eigen::MatrixXd& preprocessed, std::int64_t start, std::int64_t length, Eigen::MatrixXd& out) {
  if (start < 0 || length <= 0 || start + length > preprocessed.cols()) return false;
  out = preprocessed.middleCols(start, length);
  return true;
}

}  // namespace bcisim::decoders
