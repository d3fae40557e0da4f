#include "models/decoders/xdawn_covariance_decoder.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "models/decoders/xdawn_erp_decoder.hpp"
#include "models/ml/classifier_factory.hpp"
#include "models/ml/json_matrix.hpp"

namespace bcisim::decoders {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("xdawn covariance decoder: " + why); }

// Each row's sign so that its entry of largest magnitude (the first such) is positive.
void fix_signs(Eigen::MatrixXd& rows) {
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    Eigen::Index k = 0;
    rows.row(r).cwiseAbs().maxCoeff(&k);
    if (rows(r, k) < 0.0) rows.row(r) *= -1.0;
  }
}

}  // namespace

std::string to_string(XdawnCovarianceMethod m) { return m == XdawnCovarianceMethod::kMdm ? "mdm" : "tangent_space"; }

XdawnCovarianceMethod xdawn_covariance_method_from_string(const std::string& s) {
  if (s == "tangent_space") return XdawnCovarianceMethod::kTangentSpace;
  if (s == "mdm") return XdawnCovarianceMethod::kMdm;
  fail("unknown method '" + s + "' (tangent_space, mdm)");
}

std::string to_string(XdawnPrototypeClasses c) { return c == XdawnPrototypeClasses::kTargetOnly ? "target" : "all"; }

XdawnPrototypeClasses xdawn_prototype_classes_from_string(const std::string& s) {
  if (s == "all") return XdawnPrototypeClasses::kAll;
  if (s == "target") return XdawnPrototypeClasses::kTargetOnly;
  fail("unknown prototype classes '" + s + "' (all, target)");
}

XdawnCovarianceDecoder::XdawnCovarianceDecoder(XdawnCovarianceDecoderOptions options) : options_(std::move(options)) {
  if (options_.channels.empty()) fail("no channels");
  if (options_.filters < 1 || options_.filters > static_cast<int>(options_.channels.size())) {
    fail("filters must be in 1.." + std::to_string(options_.channels.size()) + " (the channels), got " + std::to_string(options_.filters));
  }
  if (!(options_.fs_hz > 0.0)) fail("fs_hz must be > 0");
  if (!(options_.low_hz > 0.0 && options_.low_hz < options_.high_hz && options_.high_hz < options_.fs_hz / 2.0)) {
    fail("the band must satisfy 0 < low_hz < high_hz < fs_hz / 2");
  }
  if (!(options_.window_s > 0.0)) fail("window_s must be > 0");
  if (!(options_.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
  if (!std::isfinite(options_.decision_threshold)) fail("decision_threshold must be finite");
  if (!(options_.mean.tolerance > 0.0) || options_.mean.max_iterations < 1) fail("the mean needs tolerance > 0 and max_iterations >= 1");
  if (options_.method == XdawnCovarianceMethod::kTangentSpace) {
    try {
      (void)ml::make_classifier(options_.classifier);
    } catch (const std::invalid_argument& e) {
      fail(std::string("classifier: ") + e.what());
    }
  }
  spec_ = PreprocessSpec{};  // CAR, 6th-order elliptic, 1 dB / 60 dB, as the paper's P300 decoder
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
}

std::vector<int> XdawnCovarianceDecoder::prototype_labels() const {
  return options_.prototype_classes == XdawnPrototypeClasses::kAll ? std::vector<int>{0, 1} : std::vector<int>{1};
}

int XdawnCovarianceDecoder::super_trial_rows() const {
  return 2 * options_.filters * static_cast<int>(prototype_labels().size());
}

void XdawnCovarianceDecoder::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size()) || window.cols() != samples_) {
    fail("a window of " + std::to_string(window.rows()) + " x " + std::to_string(window.cols()) + ", expected " +
         std::to_string(options_.channels.size()) + " x " + std::to_string(samples_));
  }
}

Eigen::MatrixXd XdawnCovarianceDecoder::super_trial(const Eigen::MatrixXd& window) const {
  if (filters_.size() == 0) throw std::logic_error("xdawn covariance decoder: no filters before calibrate()");
  check_window(window);
  Eigen::MatrixXd s(prototypes_.rows() + filters_.rows(), samples_);
  s.topRows(prototypes_.rows()) = prototypes_;
  s.bottomRows(filters_.rows()) = filters_ * window;
  return s;
}

Eigen::MatrixXd XdawnCovarianceDecoder::covariance(const Eigen::MatrixXd& window) const {
  return ml::spd::epoch_covariance(super_trial(window), options_.covariance);
}

void XdawnCovarianceDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic*/) {
  if (epochs.empty()) fail("no calibration epochs");
  const Eigen::Index channels = static_cast<Eigen::Index>(options_.channels.size());
  const Eigen::Index n = epochs.front().data.cols();
  bool seen[2] = {false, false};
  for (const Epoch& e : epochs) {
    if (e.data.rows() != channels) {
      fail("calibration epochs must have one row per channel (" + std::to_string(channels) + "), got " + std::to_string(e.data.rows()));
    }
    if (e.data.cols() != n) fail("calibration epochs of different lengths");
    if (!e.data.allFinite()) fail("a calibration epoch has a non-finite sample");
    if (e.label != 0 && e.label != 1) fail("labels must be 0 or 1, got " + std::to_string(e.label));
    seen[e.label] = true;
  }
  if (!seen[0] || !seen[1]) fail("both labels (0 and 1) must occur in the calibration epochs");
  if (n < 2) fail("calibration epochs need at least two samples");
  if (options_.covariance != ml::spd::CovarianceEstimator::kLedoitWolf && n <= super_trial_rows()) {
    fail("with the '" + ml::spd::to_string(options_.covariance) + "' estimator the epochs need more than " + std::to_string(super_trial_rows()) +
         " samples (the super-trial rows), got " + std::to_string(n));
  }

  // The xDAWN filters and filtered prototype of each prototype class: xdawn_filters() takes label 1
  // as the class whose mean epoch it enhances, so class c is relabelled 1 (C_X is label-free).
  const std::vector<int> classes = prototype_labels();
  const Eigen::Index k = options_.filters;
  Eigen::MatrixXd filters(k * static_cast<Eigen::Index>(classes.size()), channels);
  Eigen::MatrixXd prototypes(filters.rows(), n);
  std::vector<Epoch> relabelled = epochs;
  for (std::size_t ci = 0; ci < classes.size(); ++ci) {
    const int c = classes[ci];
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(channels, n);
    int members = 0;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      relabelled[i].label = epochs[i].label == c ? 1 : 0;
      if (epochs[i].label == c) {
        mean += epochs[i].data;
        ++members;
      }
    }
    mean /= static_cast<double>(members);
    Eigen::MatrixXd v = xdawn_filters(relabelled, options_.filters);
    fix_signs(v);
    filters.middleRows(static_cast<Eigen::Index>(ci) * k, k) = v;
    prototypes.middleRows(static_cast<Eigen::Index>(ci) * k, k) = v * mean;
  }

  XdawnCovarianceDecoder fitted(options_);
  fitted.samples_ = static_cast<int>(n);
  fitted.filters_ = std::move(filters);
  fitted.prototypes_ = std::move(prototypes);
  std::vector<Eigen::MatrixXd> covariances;
  std::vector<int> y;
  covariances.reserve(epochs.size());
  for (const Epoch& e : epochs) {
    covariances.push_back(fitted.covariance(e.data));
    y.push_back(e.label);
  }
  if (options_.method == XdawnCovarianceMethod::kMdm) {
    for (int label : {0, 1}) {
      std::vector<Eigen::MatrixXd> members;
      for (std::size_t i = 0; i < y.size(); ++i) {
        if (y[i] == label) members.push_back(covariances[i]);
      }
      fitted.class_means_.push_back(ml::spd::riemannian_mean(members, options_.mean).mean);
    }
  } else {
    fitted.reference_ = ml::spd::riemannian_mean(covariances, options_.mean).mean;
    fitted.reference_invsqrt_ = ml::spd::invsqrtm(fitted.reference_);
    const Eigen::Index d = fitted.super_trial_rows();
    Eigen::MatrixXd x(static_cast<Eigen::Index>(covariances.size()), d * (d + 1) / 2);
    for (std::size_t i = 0; i < covariances.size(); ++i) {
      x.row(static_cast<Eigen::Index>(i)) = ml::spd::tangent_vector(covariances[i], fitted.reference_invsqrt_).transpose();
    }
    fitted.classifier_ = ml::make_classifier(options_.classifier);
    fitted.classifier_->fit(x, y);
  }
  *this = std::move(fitted);
}

Eigen::VectorXd XdawnCovarianceDecoder::tangent_features(const Eigen::MatrixXd& window) const {
  if (!calibrated() || options_.method != XdawnCovarianceMethod::kTangentSpace) {
    throw std::logic_error("xdawn covariance decoder: no tangent space (not calibrated, or the mdm method)");
  }
  return ml::spd::tangent_vector(covariance(window), reference_invsqrt_);
}

Decision XdawnCovarianceDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("xdawn covariance decoder: decode() before calibrate()");
  if (!finite_window(window)) return rejected_window();
  double s = 0.0;
  if (options_.method == XdawnCovarianceMethod::kMdm) {
    const Eigen::MatrixXd c = covariance(window);
    s = ml::spd::distance(class_means_[0], c) - ml::spd::distance(class_means_[1], c);
  } else {
    s = classifier_->decision_function(tangent_features(window).transpose())(0, 0);  // the score of label 1
  }
  return {s > options_.decision_threshold ? 1 : 0, s};
}

nlohmann::json XdawnCovarianceDecoder::to_json() const {
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"method", to_string(options_.method)},
                  {"prototype_classes", to_string(options_.prototype_classes)},
                  {"covariance", ml::spd::to_string(options_.covariance)},
                  {"classifier", options_.classifier},
                  {"mean_tolerance", options_.mean.tolerance},
                  {"mean_max_iterations", options_.mean.max_iterations},
                  {"channels", options_.channels},
                  {"low_hz", options_.low_hz},
                  {"high_hz", options_.high_hz},
                  {"fs_hz", options_.fs_hz},
                  {"window_s", options_.window_s},
                  {"filters", options_.filters},
                  {"decision_threshold", options_.decision_threshold},
                  {"processing_time_s", options_.processing_time_s}};
  j["samples"] = samples_;
  j["spatial_filters"] = filters_.size() > 0 ? ml::matrix_to_json(filters_) : nlohmann::json(nullptr);
  j["prototypes"] = prototypes_.size() > 0 ? ml::matrix_to_json(prototypes_) : nlohmann::json(nullptr);
  j["reference"] = reference_.size() > 0 ? ml::matrix_to_json(reference_) : nlohmann::json(nullptr);
  nlohmann::json means = nlohmann::json::array();
  for (const Eigen::MatrixXd& m : class_means_) means.push_back(ml::matrix_to_json(m));
  j["class_means"] = means;
  j["classifier"] = classifier_ ? classifier_->to_json() : nlohmann::json(nullptr);
  return j;
}

void XdawnCovarianceDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  XdawnCovarianceDecoderOptions opt;
  opt.method = xdawn_covariance_method_from_string(o.at("method").get<std::string>());
  opt.prototype_classes = xdawn_prototype_classes_from_string(o.at("prototype_classes").get<std::string>());
  opt.covariance = ml::spd::covariance_estimator_from_string(o.at("covariance").get<std::string>());
  opt.classifier = o.at("classifier").get<std::string>();
  opt.mean.tolerance = o.at("mean_tolerance").get<double>();
  opt.mean.max_iterations = o.at("mean_max_iterations").get<int>();
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.fs_hz = o.at("fs_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.filters = o.at("filters").get<int>();
  opt.decision_threshold = o.at("decision_threshold").get<double>();
  opt.processing_time_s = o.at("processing_time_s").get<double>();
  XdawnCovarianceDecoder loaded(opt);
  loaded.samples_ = j.at("samples").get<int>();
  if (const auto& f = j.at("spatial_filters"); !f.is_null()) loaded.filters_ = ml::matrix_from_json(f);
  if (const auto& p = j.at("prototypes"); !p.is_null()) loaded.prototypes_ = ml::matrix_from_json(p);
  if (const auto& r = j.at("reference"); !r.is_null()) {
    loaded.reference_ = ml::matrix_from_json(r);
    loaded.reference_invsqrt_ = ml::spd::invsqrtm(loaded.reference_);
  }
  for (const auto& m : j.at("class_means")) loaded.class_means_.push_back(ml::matrix_from_json(m));
  if (const auto& c = j.at("classifier"); !c.is_null()) loaded.classifier_ = ml::load_classifier(c);
  if (loaded.samples_ > 0 || loaded.filters_.size() > 0 || loaded.classifier_ || !loaded.class_means_.empty()) {
    const Eigen::Index rows = opt.filters * static_cast<Eigen::Index>(loaded.prototype_labels().size());
    const Eigen::Index d = loaded.super_trial_rows();
    bool ok = loaded.samples_ > 0 && loaded.filters_.rows() == rows && loaded.filters_.cols() == static_cast<Eigen::Index>(opt.channels.size()) &&
              loaded.prototypes_.rows() == rows && loaded.prototypes_.cols() == loaded.samples_;
    if (opt.method == XdawnCovarianceMethod::kMdm) {
      ok = ok && loaded.class_means_.size() == 2 && !loaded.classifier_;
      for (const auto& m : loaded.class_means_) ok = ok && m.rows() == d && m.cols() == d;
    } else {
      ok = ok && loaded.class_means_.empty() && loaded.classifier_ && loaded.classifier_->classes() == std::vector<int>{0, 1} &&
           loaded.classifier_->n_features() == d * (d + 1) / 2 && loaded.reference_.rows() == d;
    }
    if (!ok) fail("the saved model does not match its options");
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
