#pragma once
// REFERENCE motor-imagery decoders from Riemannian geometry (Barachant, Bonnet, Congedo and Jutten,
// IEEE TBME 59(4), 2012; Barachant et al., Neurocomputing 112, 2013), the field's strongest
// general-purpose MI methods in MOABB's benchmarks. Not the pipeline of any paper bcisim
// reproduces: they show how much of the simulated MI a modern method finds, beside a paper's own.
//
// Both map each window to its spatial covariance (models/ml/spd_geometry.hpp, epoch_covariance,
// estimator `covariance`) and then:
//  * kMdm, minimum distance to the mean (TBME 2012, Algorithm 1): one Riemannian mean per class
//    on the calibration epochs; a window's class is the nearest mean in the Riemannian distance;
//  * kTangentSpace (Neurocomputing 2013; MOABB's "TS + LR"): the covariances mapped to the tangent
//    space at the Riemannian mean of all calibration covariances (d (d + 1) / 2 features), then a
//    linear classifier (`classifier`, default logistic regression, as pyRiemann's TSclassifier).
// Multi-class directly (no two-stage hierarchy): labels are those of the calibration epochs
// (e.g. 0 rest, 1 left, 2 right of run::calibration_epochs), 0 must be among them.
//
// Decision.score: kMdm, the distance to the runner-up mean minus that to the nearest (>= 0);
// kTangentSpace, the classifier's decision value of the chosen class minus the largest other
// (>= 0; for two classes |score|), so positive as decoder.hpp asks.
//
// Preprocessing: CAR and the 6th-order elliptic band-pass of `low_hz`-`high_hz` on `channels`
// (defaults: the 8-24 Hz band and the six channels of the Rakshit 2020 MI decoder, so that the
// two see the same signal).
#include <memory>
#include <string>
#include <vector>

#include "models/decoders/decoder.hpp"
#include "models/ml/classifier.hpp"
#include "models/ml/spd_geometry.hpp"

namespace bcisim::decoders {

enum class RiemannianMethod { kMdm, kTangentSpace };
std::string to_string(RiemannianMethod m);                    // "mdm", "tangent_space"
RiemannianMethod riemannian_method_from_string(const std::string& s);  // throws std::invalid_argument

struct RiemannianDecoderOptions {
  RiemannianMethod method = RiemannianMethod::kTangentSpace;
  ml::spd::CovarianceEstimator covariance = ml::spd::CovarianceEstimator::kSampleBiased;  // pyRiemann's 'scm'
  std::string classifier = "logistic_regression";  // kTangentSpace only (ml::classifier_names())
  ml::spd::MeanOptions mean;
  double fs_hz = 200.0;
  double window_s = 1.0;  // before calibration; calibrate() adopts its epochs' length
  std::vector<std::string> channels{"C3", "C4", "Cz", "P3", "P4", "Pz"};
  double low_hz = 8.0;
  double high_hz = 24.0;
  double processing_time_s = 0.422;  // Table V's MI "Time (s)" of Rakshit 2020, for a like-for-like loop
};

class RiemannianDecoder final : public Decoder {
 public:
  static constexpr const char* kName = "riemannian";
  // Throws std::invalid_argument for an unusable option (no channels, a band not inside
  // (0, fs / 2), window_s <= 0, processing_time_s < 0, an unknown classifier).
  explicit RiemannianDecoder(RiemannianDecoderOptions options = {});

  std::string name() const override { return kName; }
  const PreprocessSpec& preprocess() const override { return spec_; }
  double window_s() const override { return window_samples_ > 0 ? static_cast<double>(window_samples_) / options_.fs_hz : options_.window_s; }
  double processing_time_s() const override { return options_.processing_time_s; }
  std::vector<int> labels() const override;
  // Epochs: decoder channels x samples, one shape, at least two labels, 0 among them, at least
  // one epoch per label. Deterministic: rng is not drawn from.
  void calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) override;
  Decision decode(const Eigen::MatrixXd& window) const override;
  nlohmann::json to_json() const override;
  void load_json(const nlohmann::json& j) override;

  const RiemannianDecoderOptions& options() const { return options_; }
  bool calibrated() const { return !classes_.empty(); }
  // The covariance of one window (the decoder's estimator).
  Eigen::MatrixXd covariance(const Eigen::MatrixXd& window) const;
  // kMdm: the class means, one per labels() entry in that order; kTangentSpace: the reference
  // point. Empty before calibration.
  const std::vector<Eigen::MatrixXd>& class_means() const { return class_means_; }
  const Eigen::MatrixXd& reference() const { return reference_; }
  // kTangentSpace: the tangent vector of a window at the reference.
  Eigen::VectorXd tangent_features(const Eigen::MatrixXd& window) const;

 private:
  void check_window(const Eigen::MatrixXd& window) const;

  RiemannianDecoderOptions options_;
  PreprocessSpec spec_;
  int window_samples_ = 0;
  std::vector<int> classes_;                  // calibration labels, ascending
  std::vector<Eigen::MatrixXd> class_means_;  // kMdm, one per classes_ entry
  Eigen::MatrixXd reference_;                 // kTangentSpace
  Eigen::MatrixXd reference_invsqrt_;
  std::unique_ptr<ml::Classifier> classifier_;
};

}  // namespace bcisim::decoders
