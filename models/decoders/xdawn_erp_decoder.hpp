#pragma once
// A REFERENCE ERP (P300) detector: xDAWN spatial filtering (Rivet, Souloumiac, Attina and Gibert,
// IEEE TBME 56(8), 2009) followed by the decimated waveform of the filtered signals and a
// Ledoit-Wolf shrinkage LDA (Blankertz et al. 2011), the field's standard single-trial P300
// pipeline (e.g. MOABB's "XDAWN + LDA"). Not the pipeline of any paper bcisim reproduces.
//
// xDAWN as pyRiemann's Xdawn (the "simplified" xDAWN of the TBME paper's algorithm, the evoked
// response estimated by the class average rather than by least squares over overlapping trials):
//   P = the mean of the target epochs (channels x n), C_P = its covariance, C_X = the covariance of
//   all calibration epochs concatenated in time (each channel centred), the filters = the
//   generalized eigenvectors of (C_P, C_X) with the `filters` largest eigenvalues, each scaled to
//   unit norm (they maximise the signal-to-signal-plus-noise ratio of the evoked response).
// Features: each filtered signal (filters x n) averaged over blocks of block_samples (50 ms at
// 200 Hz, as the ERP-waveform reference), z-scored, then the shrinkage LDA. Labels 0 (no P300) and
// 1 (P300); decode() says 1 when the LDA's decision value > decision_threshold; score = that value.
// Preprocessing: CAR and the 0.1-10 Hz 6th-order elliptic band-pass of the paper's P300 decoder,
// on all nine electrodes of Rakshit 2020 (xDAWN needs more channels than Fz/Cz/Pz to filter).
#include <string>
#include <vector>

#include "models/decoders/decoder.hpp"
#include "models/ml/lda.hpp"
#include "models/ml/standard_scaler.hpp"

namespace bcisim::decoders {

struct XdawnErpDecoderOptions {
  std::vector<std::string> channels{"Fz", "C3", "C4", "Cz", "P3", "P4", "Pz", "O1", "O2"};
  double low_hz = 0.1;
  double high_hz = 10.0;
  double fs_hz = 200.0;
  double window_s = 1.0;   // before calibration; calibrate() adopts its epochs' length
  int filters = 4;         // xDAWN components kept (Rivet et al. use a few; pyRiemann's default 4)
  int block_samples = 10;  // 50 ms at 200 Hz
  double decision_threshold = 0.0;
  double processing_time_s = 0.108;  // Table V's P300 "Time (s)" of Rakshit 2020, for a like-for-like loop
};

class XdawnErpDecoder final : public Decoder {
 public:
  static constexpr const char* kName = "xdawn_erp";
  // Throws std::invalid_argument for unusable options (no channels, filters < 1 or more than the
  // channels, block_samples < 1, a band not inside (0, fs / 2), window_s <= 0).
  explicit XdawnErpDecoder(XdawnErpDecoderOptions options = {});

  std::string name() const override { return kName; }
  const PreprocessSpec& preprocess() const override { return spec_; }
  double window_s() const override { return samples_ > 0 ? static_cast<double>(samples_) / options_.fs_hz : options_.window_s; }
  double processing_time_s() const override { return options_.processing_time_s; }
  std::vector<int> labels() const override { return {0, 1}; }
  // Epochs: channels x n (one n, a multiple of block_samples), labels 0 and 1 both present.
  void calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) override;
  Decision decode(const Eigen::MatrixXd& window) const override;
  nlohmann::json to_json() const override;
  void load_json(const nlohmann::json& j) override;

  const XdawnErpDecoderOptions& options() const { return options_; }
  bool calibrated() const { return lda_.fitted(); }
  // filters x channels, rows in decreasing eigenvalue order; empty before calibration.
  const Eigen::MatrixXd& spatial_filters() const { return filters_; }
  // The feature vector of one window (before z-scoring).
  Eigen::VectorXd features(const Eigen::MatrixXd& window) const;

 private:
  XdawnErpDecoderOptions options_;
  PreprocessSpec spec_;
  int samples_ = 0;
  Eigen::MatrixXd filters_;
  ml::StandardScaler scaler_;
  ml::Lda lda_;
};

// The xDAWN filters of labelled epochs (target label 1): filters x channels (see the header).
Eigen::MatrixXd xdawn_filters(const std::vector<Epoch>& epochs, int filters);

}  // namespace bcisim::decoders
