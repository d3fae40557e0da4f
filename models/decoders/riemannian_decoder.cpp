#include "models/decoders/riemannian_decoder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "models/ml/classifier_factory.hpp"
#include "models/ml/json_matrix.hpp"

namespace bcisim::decoders {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("riemannian decoder: " + why); }

}  // namespace

std::string to_string(RiemannianMethod m) { return m == RiemannianMethod::kMdm ? "mdm" : "tangent_space"; }

RiemannianMethod riemannian_method_from_string(const std::string& s) {
  if (s == "mdm") return RiemannianMethod::kMdm;
  if (s == "tangent_space") return RiemannianMethod::kTangentSpace;
  fail("unknown method '" + s + "' (mdm, tangent_space)");
}

RiemannianDecoder::RiemannianDecoder(RiemannianDecoderOptions options) : options_(std::move(options)) {
  if (options_.channels.empty()) fail("no channels");
  if (!(options_.fs_hz > 0.0)) fail("fs_hz must be > 0");
  if (!(options_.low_hz > 0.0 && options_.low_hz < options_.high_hz && options_.high_hz < options_.fs_hz / 2.0)) {
    fail("the band must satisfy 0 < low_hz < high_hz < fs_hz / 2");
  }
  if (!(options_.window_s > 0.0)) fail("window_s must be > 0");
  if (!(options_.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
  if (options_.method == RiemannianMethod::kTangentSpace) (void)ml::make_classifier(options_.classifier);  // throws for an unknown name
  spec_ = PreprocessSpec{};  // CAR, N = 3 (6th order), 1 dB, 60 dB, as the MI decoder's
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
}

std::vector<int> RiemannianDecoder::labels() const { return calibrated() ? classes_ : std::vector<int>{0, 1, 2}; }

Eigen::MatrixXd RiemannianDecoder::covariance(const Eigen::MatrixXd& window) const {
  return ml::spd::epoch_covariance(window, options_.covariance);
}

void RiemannianDecoder::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size()) || window.cols() != window_samples_) {
    fail("a window of " + std::to_string(window.rows()) + " x " + std::to_string(window.cols()) + ", expected " +
         std::to_string(options_.channels.size()) + " x " + std::to_string(window_samples_));
  }
}

void RiemannianDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng*/) {
  if (epochs.empty()) fail("no calibration epochs");
  const Eigen::Index channels = static_cast<Eigen::Index>(options_.channels.size());
  const Eigen::Index samples = epochs.front().data.cols();
  std::vector<Eigen::MatrixXd> covariances;
  std::vector<int> y;
  covariances.reserve(epochs.size());
  for (const Epoch& e : epochs) {
    if (e.data.rows() != channels || e.data.cols() != samples) fail("calibration epochs of different shapes");
    covariances.push_back(covariance(e.data));
    y.push_back(e.label);
  }
  std::vector<int> classes = y;
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  if (classes.size() < 2 || classes.front() != 0) fail("calibration needs at least two labels, 0 among them");
  window_samples_ = static_cast<int>(samples);
  classes_ = classes;
  class_means_.clear();
  classifier_.reset();
  if (options_.method == RiemannianMethod::kMdm) {
    for (int label : classes_) {
      std::vector<Eigen::MatrixXd> members;
      for (std::size_t i = 0; i < y.size(); ++i) {
        if (y[i] == label) members.push_back(covariances[i]);
      }
      class_means_.push_back(ml::spd::riemannian_mean(members, options_.mean).mean);
    }
    return;
  }
  reference_ = ml::spd::riemannian_mean(covariances, options_.mean).mean;
  reference_invsqrt_ = ml::spd::invsqrtm(reference_);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(covariances.size()), channels * (channels + 1) / 2);
  for (std::size_t i = 0; i < covariances.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = ml::spd::tangent_vector(covariances[i], reference_invsqrt_).transpose();
  }
  classifier_ = ml::make_classifier(options_.classifier);
  classifier_->fit(x, y);
}

Eigen::VectorXd RiemannianDecoder::tangent_features(const Eigen::MatrixXd& window) const {
  if (!calibrated() || options_.method != RiemannianMethod::kTangentSpace) throw std::logic_error("riemannian decoder: no tangent space yet");
  check_window(window);
  return ml::spd::tangent_vector(covariance(window), reference_invsqrt_);
}

Decision RiemannianDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("riemannian decoder: decode() before calibrate()");
  check_window(window);
  if (!finite_window(window)) return rejected_window();
  Decision d;
  if (options_.method == RiemannianMethod::kMdm) {
    const Eigen::MatrixXd c = covariance(window);
    double best = std::numeric_limits<double>::infinity(), second = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < class_means_.size(); ++k) {
      const double dist = ml::spd::distance(class_means_[k], c);
      if (dist < best) {  // the first minimum wins a tie (numpy's argmin)
        second = best;
        best = dist;
        d.label = classes_[k];
      } else if (dist < second) {
        second = dist;
      }
    }
    d.score = second - best;
    return d;
  }
  const Eigen::VectorXd f = tangent_features(window);
  const Eigen::MatrixXd scores = classifier_->decision_function(f.transpose());
  if (scores.cols() == 1) {
    const double s = scores(0, 0);
    d.label = s > 0.0 ? classes_[1] : classes_[0];
    d.score = std::abs(s);
    return d;
  }
  Eigen::Index best = 0;
  for (Eigen::Index k = 1; k < scores.cols(); ++k) {
    if (scores(0, k) > scores(0, best)) best = k;
  }
  double runner_up = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < scores.cols(); ++k) {
    if (k != best) runner_up = std::max(runner_up, scores(0, k));
  }
  d.label = classes_[static_cast<std::size_t>(best)];
  d.score = scores(0, best) - runner_up;
  return d;
}

nlohmann::json RiemannianDecoder::to_json() const {
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"method", to_string(options_.method)},
                  {"covariance", ml::spd::to_string(options_.covariance)},
                  {"classifier", options_.classifier},
                  {"mean_tolerance", options_.mean.tolerance},
                  {"mean_max_iterations", options_.mean.max_iterations},
                  {"fs_hz", options_.fs_hz},
                  {"window_s", options_.window_s},
                  {"channels", options_.channels},
                  {"low_hz", options_.low_hz},
                  {"high_hz", options_.high_hz},
                  {"processing_time_s", options_.processing_time_s}};
  j["window_samples"] = window_samples_;
  j["classes"] = classes_;
  nlohmann::json means = nlohmann::json::array();
  for (const Eigen::MatrixXd& m : class_means_) means.push_back(ml::matrix_to_json(m));
  j["class_means"] = means;
  j["reference"] = reference_.size() > 0 ? ml::matrix_to_json(reference_) : nlohmann::json(nullptr);
  j["classifier"] = classifier_ ? classifier_->to_json() : nlohmann::json(nullptr);
  return j;
}

void RiemannianDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  RiemannianDecoderOptions opt;
  opt.method = riemannian_method_from_string(o.at("method").get<std::string>());
  opt.covariance = ml::spd::covariance_estimator_from_string(o.at("covariance").get<std::string>());
  opt.classifier = o.at("classifier").get<std::string>();
  opt.mean.tolerance = o.at("mean_tolerance").get<double>();
  opt.mean.max_iterations = o.at("mean_max_iterations").get<int>();
  opt.fs_hz = o.at("fs_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.processing_time_s = o.at("processing_time_s").get<double>();
  RiemannianDecoder loaded(opt);
  loaded.window_samples_ = j.at("window_samples").get<int>();
  loaded.classes_ = j.at("classes").get<std::vector<int>>();
  for (const auto& m : j.at("class_means")) loaded.class_means_.push_back(ml::matrix_from_json(m));
  if (const auto& r = j.at("reference"); !r.is_null()) {
    loaded.reference_ = ml::matrix_from_json(r);
    loaded.reference_invsqrt_ = ml::spd::invsqrtm(loaded.reference_);
  }
  if (const auto& c = j.at("classifier"); !c.is_null()) loaded.classifier_ = ml::load_classifier(c);
  if (loaded.calibrated()) {
    const bool mdm_ok = opt.method == RiemannianMethod::kMdm && loaded.class_means_.size() == loaded.classes_.size();
    const bool ts_ok = opt.method == RiemannianMethod::kTangentSpace && loaded.classifier_ && loaded.reference_.size() > 0 &&
                       loaded.classifier_->classes() == loaded.classes_;
    if (!mdm_ok && !ts_ok) fail("the saved model does not match its method and classes");
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
