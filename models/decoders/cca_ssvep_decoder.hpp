#pragma once
// A REFERENCE SSVEP decoder: standard canonical correlation analysis (CCA; Lin, Zhang, Wu and Gao
// 2006, IEEE Trans. Biomed. Eng. 53(12)), the field's usual training-free baseline. It is not the
// pipeline of any paper bcisim reproduces; it lets one judge how hard the simulated SSVEP is
// independently of the AR + PSO + SVM hierarchy of Rakshit 2020 (ssvep_decoder.hpp).
//
// Scores. For a window X (channels x n samples, uV) and stimulus frequency f, the reference is
//   Y_f = [sin(2 pi h f t); cos(2 pi h f t)],  h = 1..Nh,  t = i / fs,  i = 0..n-1
// and rho_f = the largest canonical correlation of the rows of X and of Y_f, in [0, 1]
// (REFERENCE.md, "SSVEP": Nh = 3 to 5; default 3, the simulated SSVEP has f, 2f and 3f; the
// 30 Hz band edge already removes 3 x 12 Hz, and Nh 2 to 5 score within 1 point of each other
// on the simulated sessions, see the test's DISABLED_SevenInstanceReport).
// Harmonics h f at or above the Nyquist frequency fs / 2 are left out of Y_f: at fs / 2 the sine
// is identically zero, above it the harmonic aliases onto a lower frequency. CCA is computed the
// numerically robust way: centre the rows, a rank-revealing thin QR of X^T and of Y^T, then the
// largest singular value of Qx^T Qy (never the covariance inverses). rho is invariant to the scale
// and offset of each channel, so it needs no units, and it is 0 for a window without variance.
//
// Decisions. argmax_frequency() is the classical training-free rule (the label of the largest
// rho; it never says "no SSVEP"), the 3-class figure the literature quotes. decode() instead
// learns the rest class: the feature vector is (rho_1..rho_F) and a multi-class LDA with
// Ledoit-Wolf shrinkage (models/ml/lda.hpp, lsqr solver) is fitted on the calibration epochs,
// so "not gazing" is learnt rather than thresholded by hand.
// labels(): {0, 1, .., F}: 0 = no SSVEP, k = gazing at stimulus_hz[k-1] (run::calibration_epochs).
//
// Decision.score: the LDA decision value of the chosen class MINUS the largest decision value of
// the other classes (>= 0), i.e. the log posterior odds of the decision against the runner-up
// under the LDA model. The raw multi-class decision values carry a common additive term and have
// no sign of their own; the margin is positive for the chosen class as decoder.hpp asks.
//
// Preprocessing: O1, O2, CAR and the 0.1-30 Hz 6th-order elliptic band-pass, the same electrodes
// and spec as the paper's SSVEP decoder, so that the two decoders see the same signal (tested).
//
// Filter-bank CCA (FBCCA; Chen, Wang, Gao, Jung and Gao, J. Neural Eng. 12, 046008, 2015), when
// sub_band_low_hz is not empty: each window is filtered into N sub-bands [low_n, sub_band_high_hz]
// by zero-phase (forward-backward, scipy's sosfiltfilt) Chebyshev type I band-passes (Chen's
// filter type, order sub_band_order, ripple sub_band_ripple_db), standard CCA runs on each, and
// the feature of frequency k is
//   rho~_k = sum_n w(n) rho_k(n)^2,   w(n) = n^-a + b   (Chen's eq. 6-7, a = 1.25, b = 0.25).
// Chen's sub-bands start at 8 n Hz for stimuli of 8-15.8 Hz (the first must start below the
// lowest stimulus); bcisim's default for Rakshit's 7, 10 and 12 Hz LEDs starts at 6 n Hz, n = 1..5,
// up to 80 Hz, at 200 Hz sampling, with Nh = 5 harmonics (Chen's). The decoder's band-pass must
// then pass the sub-bands (the reference factory sets 3-90 Hz). correlations() returns rho~, and
// the argmax and the LDA work on it exactly as on rho.
#include <string>
#include <vector>

#include "models/decoders/decoder.hpp"
#include "models/dsp/sos.hpp"
#include "models/ml/lda.hpp"

namespace bcisim::decoders {

// The references of standard CCA for one window length: one Y_f per stimulus frequency, with an
// orthonormal basis of its centred rows precomputed (the part of CCA that does not depend on X).
class CcaReferences {
 public:
  CcaReferences() = default;  // no frequencies, 0 samples
  // Throws std::invalid_argument for no frequency, a frequency <= 0, harmonics < 1, fs <= 0,
  // samples < 2, or a frequency with no harmonic below fs / 2.
  CcaReferences(const std::vector<double>& stimulus_hz, int harmonics, double fs_hz, int samples);

  int samples() const { return samples_; }
  int frequency_count() const { return static_cast<int>(signals_.size()); }
  // Y_k for frequency index k in [0, frequency_count()): (2 x harmonics kept) x samples.
  const Eigen::MatrixXd& signals(int k) const { return signals_.at(static_cast<std::size_t>(k)); }
  int harmonics_kept(int k) const { return static_cast<int>(signals(k).rows() / 2); }
  // Orthonormal basis (samples x rank) of the column space of the centred Y_k^T.
  Eigen::MatrixXd basis(int k) const;

 private:
  friend Eigen::VectorXd cca_correlations(const Eigen::MatrixXd& window, const CcaReferences& references);

  int samples_ = 0;
  std::vector<Eigen::MatrixXd> signals_;
  Eigen::MatrixXd bases_;             // every basis side by side: samples x sum of ranks
  std::vector<Eigen::Index> offset_;  // first column of basis k in bases_
  std::vector<Eigen::Index> rank_;
};

// Largest canonical correlation between the rows of x (p x n) and the rows of y (q x n), in
// [0, 1]; 0 if either has no variance. Throws std::invalid_argument if the column counts differ.
double canonical_correlation(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y);
// rho_f for every frequency of `references` (same result as canonical_correlation with each
// signals(k), computed with one QR of the window). window: any channels x references.samples();
// throws std::invalid_argument for another sample count.
Eigen::VectorXd cca_correlations(const Eigen::MatrixXd& window, const CcaReferences& references);

struct CcaSsvepDecoderOptions {
  std::vector<double> stimulus_hz{7.0, 10.0, 12.0};  // Rakshit 2020 Table II, the three LEDs
  int harmonics = 3;                                 // Nh (REFERENCE.md: 3 to 5)
  double fs_hz = 200.0;                              // sampling rate of the preprocessed epochs
  // Window of decode() before calibration; calibrate() adopts its epochs' length, as the paper's
  // decoders do (the online loop cuts calibration epochs at online.window).
  double window_s = 1.0;
  std::vector<std::string> channels{"O1", "O2"};  // as SsvepDecoderOptions, for a fair comparison
  double low_hz = 0.1;                            // band-pass of SsvepDecoderOptions (Sec. III.B.1)
  double high_hz = 30.0;
  // Modelled processing time of one decode(): Table V's SSVEP "Time (s)", so that online timing
  // is comparable with the paper's decoder (CCA itself is far cheaper).
  double processing_time_s = 0.091;
  // FBCCA (see the header comment); empty = standard CCA.
  std::vector<double> sub_band_low_hz;
  double sub_band_high_hz = 80.0;
  int sub_band_order = 4;
  double sub_band_ripple_db = 0.5;
  double weight_a = 1.25;
  double weight_b = 0.25;
};
// The FBCCA options of the header comment for bcisim's LEDs (7, 10, 12 Hz at 200 Hz).
CcaSsvepDecoderOptions fbcca_options(CcaSsvepDecoderOptions base);

class CcaSsvepDecoder final : public Decoder {
 public:
  static constexpr const char* kName = "cca_ssvep";

  CcaSsvepDecoder();  // default options
  // Throws std::invalid_argument for invalid options: those CcaReferences rejects, no channels,
  // window_s <= 0, low_hz / high_hz not 0 < low < high < fs / 2, processing_time_s < 0.
  explicit CcaSsvepDecoder(const CcaSsvepDecoderOptions& options);

  std::string name() const override { return kName; }
  const PreprocessSpec& preprocess() const override { return spec_; }
  double window_s() const override { return options_.window_s; }
  double processing_time_s() const override { return options_.processing_time_s; }
  std::vector<int> labels() const override;
  // Fits the LDA on the correlations of `epochs` (decoder channels x samples, labels 0..F, every
  // label present, one shape); the references are rebuilt for the epochs' sample count. Throws
  // std::invalid_argument otherwise. Deterministic: `rng` is not used.
  void calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) override;
  // Throws std::logic_error before calibration, std::invalid_argument for a window of another
  // shape than the calibration epochs.
  Decision decode(const Eigen::MatrixXd& window) const override;
  nlohmann::json to_json() const override;
  void load_json(const nlohmann::json& j) override;

  const CcaSsvepDecoderOptions& options() const { return options_; }
  bool calibrated() const { return lda_.fitted(); }
  // Samples per window: round(window_s * fs_hz) until calibrated, then the epochs' length.
  int window_samples() const { return references_.samples(); }
  const CcaReferences& references() const { return references_; }
  const ml::Lda& lda() const { return lda_; }
  bool filter_bank() const { return !bank_.empty(); }
  const std::vector<dsp::Sos>& sub_bands() const { return bank_; }

  // (rho_1..rho_F) of a window of channels.size() x window_samples(); usable before calibration.
  // Throws std::invalid_argument for another shape.
  Eigen::VectorXd correlations(const Eigen::MatrixXd& window) const;
  // Training-free CCA: 1 + the index of the largest rho (first maximum), in 1..F.
  int argmax_frequency(const Eigen::MatrixXd& window) const;
  // decode() from precomputed correlations (decode(w) = decide(correlations(w))).
  Decision decide(const Eigen::VectorXd& correlations) const;

 private:
  void update_spec();
  void check_window(const Eigen::MatrixXd& window) const;
  Eigen::VectorXd features(const Eigen::MatrixXd& data, const CcaReferences& references) const;  // rho or FBCCA's rho~

  CcaSsvepDecoderOptions options_;
  PreprocessSpec spec_;
  CcaReferences references_;
  ml::Lda lda_;
  std::vector<dsp::Sos> bank_;  // FBCCA's sub-band filters (empty: standard CCA)
};

}  // namespace bcisim::decoders
