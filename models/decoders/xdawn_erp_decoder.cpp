#include "models/decoders/xdawn_erp_decoder.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "models/ml/json_matrix.hpp"
#include "models/ml/spd_geometry.hpp"

namespace bcisim::decoders {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("xdawn erp decoder: " + why); }

ml::Lda make_lda() {
  ml::LdaParams p;
  p.solver = ml::LdaSolver::kLsqr;
  p.shrinkage = ml::LdaShrinkage::kLedoitWolf;
  return ml::Lda(p);
}

}  // namespace

Eigen::MatrixXd xdawn_filters(const std::vector<Epoch>& epochs, int filters) {
  if (epochs.empty()) fail("no epochs");
  const Eigen::Index channels = epochs.front().data.rows();
  const Eigen::Index n = epochs.front().data.cols();
  if (filters < 1 || filters > channels) fail("filters must be in 1.." + std::to_string(channels));
  Eigen::MatrixXd evoked = Eigen::MatrixXd::Zero(channels, n);
  Eigen::MatrixXd all(channels, n * static_cast<Eigen::Index>(epochs.size()));
  int targets = 0;
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    const Epoch& e = epochs[i];
    if (e.data.rows() != channels || e.data.cols() != n) fail("epochs of different shapes");
    all.middleCols(static_cast<Eigen::Index>(i) * n, n) = e.data;
    if (e.label == 1) {
      evoked += e.data;
      ++targets;
    }
  }
  if (targets == 0) fail("no target (label 1) epoch");
  evoked /= static_cast<double>(targets);
  // pyRiemann's 'scm' covariances: each channel centred, divided by the sample count.
  const Eigen::MatrixXd c_p = ml::spd::epoch_covariance(evoked, ml::spd::CovarianceEstimator::kSampleBiased);
  const Eigen::MatrixXd c_x = ml::spd::epoch_covariance(all, ml::spd::CovarianceEstimator::kSampleBiased);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c_p, c_x);  // C_P v = lambda C_X v
  if (eig.info() != Eigen::Success) fail("the generalized eigenproblem failed (a singular signal covariance?)");
  Eigen::MatrixXd out(filters, channels);
  for (int k = 0; k < filters; ++k) {
    // Eigen sorts ascending: the largest last.
    const Eigen::VectorXd v = eig.eigenvectors().col(channels - 1 - k);
    out.row(k) = (v / v.norm()).transpose();
  }
  return out;
}

XdawnErpDecoder::XdawnErpDecoder(XdawnErpDecoderOptions options) : options_(std::move(options)), lda_(make_lda()) {
  if (options_.channels.empty()) fail("no channels");
  if (options_.filters < 1 || options_.filters > static_cast<int>(options_.channels.size())) fail("filters must be in 1..channels");
  if (options_.block_samples < 1) fail("block_samples must be >= 1");
  if (!(options_.fs_hz > 0.0 && options_.low_hz > 0.0 && options_.low_hz < options_.high_hz && options_.high_hz < options_.fs_hz / 2.0)) {
    fail("the band must satisfy 0 < low_hz < high_hz < fs_hz / 2");
  }
  if (!(options_.window_s > 0.0)) fail("window_s must be > 0");
  if (!(options_.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
  spec_ = PreprocessSpec{};  // CAR, 6th-order elliptic, 1 dB / 60 dB, as the paper's P300 decoder
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
}

Eigen::VectorXd XdawnErpDecoder::features(const Eigen::MatrixXd& window) const {
  if (filters_.size() == 0) throw std::logic_error("xdawn erp decoder: no filters before calibrate()");
  if (window.rows() != filters_.cols() || window.cols() != samples_) {
    fail("a window of " + std::to_string(window.rows()) + " x " + std::to_string(window.cols()) + ", expected " +
         std::to_string(filters_.cols()) + " x " + std::to_string(samples_));
  }
  const Eigen::MatrixXd filtered = filters_ * window;
  const int blocks = samples_ / options_.block_samples;
  Eigen::VectorXd f(filtered.rows() * blocks);
  for (Eigen::Index r = 0; r < filtered.rows(); ++r) {
    for (int b = 0; b < blocks; ++b) f(r * blocks + b) = filtered.row(r).segment(b * options_.block_samples, options_.block_samples).mean();
  }
  return f;
}

void XdawnErpDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic*/) {
  if (epochs.empty()) fail("no calibration epochs");
  const Eigen::Index n = epochs.front().data.cols();
  if (epochs.front().data.rows() != static_cast<Eigen::Index>(options_.channels.size())) fail("epochs must have one row per channel");
  if (n < options_.block_samples || n % options_.block_samples != 0) fail("the epoch length must be a multiple of block_samples");
  bool seen[2] = {false, false};
  for (const Epoch& e : epochs) {
    if (e.label != 0 && e.label != 1) fail("labels must be 0 or 1");
    seen[e.label] = true;
  }
  if (!seen[0] || !seen[1]) fail("both labels (0 and 1) must occur");
  filters_ = xdawn_filters(epochs, options_.filters);
  samples_ = static_cast<int>(n);
  const int blocks = samples_ / options_.block_samples;
  Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), options_.filters * blocks);
  ml::Labels y;
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = features(epochs[i].data).transpose();
    y.push_back(epochs[i].label);
  }
  scaler_ = ml::StandardScaler{};
  const Eigen::MatrixXd z = scaler_.fit_transform(x);
  ml::Lda lda = make_lda();
  lda.fit(z, y);
  lda_ = std::move(lda);
}

Decision XdawnErpDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("xdawn erp decoder: decode() before calibrate()");
  if (!finite_window(window)) return rejected_window();
  const Eigen::MatrixXd z = scaler_.transform(features(window).transpose());
  const double s = lda_.decision_function(z)(0, 0);  // the score of label 1
  return {s > options_.decision_threshold ? 1 : 0, s};
}

nlohmann::json XdawnErpDecoder::to_json() const {
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"channels", options_.channels},     {"low_hz", options_.low_hz},
                  {"high_hz", options_.high_hz},       {"fs_hz", options_.fs_hz},
                  {"window_s", options_.window_s},     {"filters", options_.filters},
                  {"block_samples", options_.block_samples}, {"decision_threshold", options_.decision_threshold},
                  {"processing_time_s", options_.processing_time_s}};
  j["samples"] = samples_;
  j["spatial_filters"] = filters_.size() > 0 ? ml::matrix_to_json(filters_) : nlohmann::json(nullptr);
  j["scaler"] = scaler_.fitted() ? scaler_.to_json() : nlohmann::json(nullptr);
  j["lda"] = calibrated() ? lda_.to_json() : nlohmann::json(nullptr);
  return j;
}

void XdawnErpDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  XdawnErpDecoderOptions opt;
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.fs_hz = o.at("fs_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.filters = o.at("filters").get<int>();
  opt.block_samples = o.at("block_samples").get<int>();
  opt.decision_threshold = o.at("decision_threshold").get<double>();
  opt.processing_time_s = o.at("processing_time_s").get<double>();
  XdawnErpDecoder loaded(opt);
  loaded.samples_ = j.at("samples").get<int>();
  if (const auto& f = j.at("spatial_filters"); !f.is_null()) loaded.filters_ = ml::matrix_from_json(f);
  if (const auto& s = j.at("scaler"); !s.is_null()) loaded.scaler_ = ml::StandardScaler::from_json(s);
  if (const auto& l = j.at("lda"); !l.is_null()) {
    loaded.lda_.load_json(l);
    if (loaded.filters_.rows() != opt.filters || loaded.lda_.n_features() != opt.filters * (loaded.samples_ / opt.block_samples)) {
      fail("the saved model does not match its options");
    }
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
