#include "models/decoders/rakshit2020/p300_decoder.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "models/ml/classifier_factory.hpp"
#include "models/ml/linear_svm.hpp"

namespace bcisim::decoders {

namespace {

std::string band_type_name(dsp::BandType t) {
  switch (t) {
    case dsp::BandType::kLowpass: return "lowpass";
    case dsp::BandType::kHighpass: return "highpass";
    case dsp::BandType::kBandpass: return "bandpass";
    case dsp::BandType::kBandstop: return "bandstop";
  }
  return "bandpass";
}

dsp::BandType band_type_from(const std::string& s) {
  if (s == "lowpass") return dsp::BandType::kLowpass;
  if (s == "highpass") return dsp::BandType::kHighpass;
  if (s == "bandpass") return dsp::BandType::kBandpass;
  if (s == "bandstop") return dsp::BandType::kBandstop;
  throw std::invalid_argument("P300 decoder: unknown band type '" + s + "'");
}

std::unique_ptr<ml::Classifier> make_final_stage(const P300DecoderOptions& o) {
  if (o.classifier == ml::LinearSvm::kName) {
    ml::LinearSvmParams p;
    p.c = o.linear_svm_c;
    return std::make_unique<ml::LinearSvm>(p);
  }
  return ml::make_classifier(o.classifier);
}

Eigen::MatrixXd select_columns(const Eigen::MatrixXd& x, const std::vector<int>& cols) {
  Eigen::MatrixXd out(x.rows(), static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < cols.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = x.col(cols[i]);
  return out;
}

}  // namespace

nlohmann::json to_json(const P300DecoderOptions& o) {
  return {{"name", o.name},
          {"channels", o.channels},
          {"band", {{"type", band_type_name(o.band.type)}, {"f1_hz", o.band.f1_hz}, {"f2_hz", o.band.f2_hz}}},
          {"fs_hz", o.fs_hz},
          {"window_s", o.window_s},
          {"aar", to_json(o.aar)},
          {"feature_kind", o.feature_kind == P300DecoderOptions::FeatureKind::kAar ? "aar" : "waveform_blocks"},
          {"use_pso", o.use_pso},
          {"pso_features", o.pso_features},
          {"pso", ml::to_json(o.pso)},
          {"classifier", o.classifier},
          {"linear_svm_c", o.linear_svm_c},
          {"decision_threshold", o.decision_threshold},
          {"processing_time_s", o.processing_time_s}};
}

P300DecoderOptions p300_decoder_options_from_json(const nlohmann::json& j) {
  P300DecoderOptions o;
  o.name = j.at("name").get<std::string>();
  o.channels = j.at("channels").get<std::vector<std::string>>();
  const auto& b = j.at("band");
  o.band = {band_type_from(b.at("type").get<std::string>()), b.at("f1_hz").get<double>(), b.at("f2_hz").get<double>()};
  o.fs_hz = j.at("fs_hz").get<double>();
  o.window_s = j.at("window_s").get<double>();
  o.aar = aar_feature_options_from_json(j.at("aar"));
  const auto kind = j.at("feature_kind").get<std::string>();
  if (kind != "aar" && kind != "waveform_blocks") throw std::invalid_argument("P300 decoder: unknown feature_kind '" + kind + "'");
  o.feature_kind = kind == "aar" ? P300DecoderOptions::FeatureKind::kAar : P300DecoderOptions::FeatureKind::kWaveformBlocks;
  o.use_pso = j.at("use_pso").get<bool>();
  o.pso_features = j.at("pso_features").get<int>();
  o.pso = ml::pso_params_from_json(j.at("pso"));
  o.classifier = j.at("classifier").get<std::string>();
  o.linear_svm_c = j.at("linear_svm_c").get<double>();
  o.decision_threshold = j.at("decision_threshold").get<double>();
  o.processing_time_s = j.at("processing_time_s").get<double>();
  return o;
}

P300Decoder::P300Decoder(Options options) : options_(std::move(options)) {
  spec_.common_average_reference = true;  // Sec. III.A
  spec_.band = options_.band;
  spec_.order_n = 3;  // 6th-order band-pass (scipy N = 3)
  spec_.passband_ripple_db = 1.0;
  spec_.stopband_attenuation_db = 60.0;
  spec_.channels = options_.channels;
  samples_per_block(options_.aar);  // validates the averaging block
}

double P300Decoder::window_s() const {
  return window_samples_ > 0 ? window_samples_ / options_.fs_hz : options_.window_s;
}

Eigen::VectorXd P300Decoder::features(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size())) {
    throw std::invalid_argument(options_.name + " decoder: window has " + std::to_string(window.rows()) + " channels, expected " +
                                std::to_string(options_.channels.size()));
  }
  if (options_.feature_kind == Options::FeatureKind::kAar) return aar_window_features(window, options_.aar);
  // kWaveformBlocks: mean of each 10-sample block of each channel (the same blocks as the AAR
  // averaging), channel by channel.
  const int block = samples_per_block(options_.aar);
  AarFeatureOptions flat = options_.aar;
  flat.averaging = AarAveraging::kFlattenedBlocks;  // one value per block
  const int blocks = aar_features_per_channel(flat, static_cast<int>(window.cols()));
  Eigen::VectorXd out(window.rows() * blocks);
  for (Eigen::Index c = 0; c < window.rows(); ++c) {
    for (int b = 0; b < blocks; ++b) out(c * blocks + b) = window.row(c).segment(b * block, block).mean();
  }
  return out;
}

void P300Decoder::check_window(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error(options_.name + " decoder: decode() before calibrate()");
  if (window.cols() != window_samples_) {
    throw std::invalid_argument(options_.name + " decoder: window has " + std::to_string(window.cols()) +
                                " samples, calibrated on " + std::to_string(window_samples_));
  }
}

void P300Decoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) {
  if (epochs.empty()) throw std::invalid_argument(options_.name + " decoder: no calibration epochs");
  const auto n_samples = epochs.front().data.cols();
  bool has0 = false;
  bool has1 = false;
  for (const Epoch& e : epochs) {
    if (e.data.cols() != n_samples) throw std::invalid_argument(options_.name + " decoder: epochs of different lengths");
    if (e.label == 0) {
      has0 = true;
    } else if (e.label == 1) {
      has1 = true;
    } else {
      throw std::invalid_argument(options_.name + " decoder: label " + std::to_string(e.label) + " is not 0 or 1");
    }
  }
  if (!has0 || !has1) throw std::invalid_argument(options_.name + " decoder: calibration needs both labels 0 and 1");

  const int d = static_cast<int>(features(epochs.front().data).size());
  Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), d);
  ml::Labels y(epochs.size());
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    x.row(static_cast<Eigen::Index>(i)) = features(epochs[i].data).transpose();
    y[i] = epochs[i].label;
  }
  ml::StandardScaler scaler;
  const Eigen::MatrixXd z = scaler.fit_transform(x);

  std::vector<int> selected;
  if (options_.use_pso && options_.pso_features > 0 && options_.pso_features < d) {
    ml::PsoParams p = options_.pso;
    p.fixed_count(options_.pso_features);
    selected = ml::pso_select_features(z, y, p, rng).selected;
  } else {
    for (int i = 0; i < d; ++i) selected.push_back(i);
  }
  auto clf = make_final_stage(options_);
  clf->fit(select_columns(z, selected), y);

  window_samples_ = static_cast<int>(n_samples);
  scaler_ = std::move(scaler);
  selected_ = std::move(selected);
  classifier_ = std::move(clf);
}

Decision P300Decoder::decode(const Eigen::MatrixXd& window) const {
  check_window(window);
  if (!finite_window(window)) return rejected_window();
  const Eigen::VectorXd f = features(window);
  const Eigen::MatrixXd z = scaler_.transform(f.transpose());
  const Eigen::MatrixXd s = classifier_->decision_function(select_columns(z, selected_));
  Decision out;
  out.score = s(0, 0);  // score of classes()[1] = 1 (P300 present)
  out.label = out.score > options_.decision_threshold ? 1 : 0;
  return out;
}

nlohmann::json P300Decoder::to_json() const {
  nlohmann::json j{{"decoder", "p300_aar"}, {"options", decoders::to_json(options_)}, {"window_samples", window_samples_}};
  if (calibrated()) {
    j["scaler"] = scaler_.to_json();
    j["selected"] = selected_;
    j["classifier"] = classifier_->to_json();
  }
  return j;
}

void P300Decoder::load_json(const nlohmann::json& j) {
  if (j.at("decoder").get<std::string>() != "p300_aar") throw std::invalid_argument("P300 decoder: not a p300_aar model");
  P300Decoder loaded(p300_decoder_options_from_json(j.at("options")));
  loaded.window_samples_ = j.at("window_samples").get<int>();
  if (j.contains("classifier")) {
    loaded.scaler_ = ml::StandardScaler::from_json(j.at("scaler"));
    loaded.selected_ = j.at("selected").get<std::vector<int>>();
    loaded.classifier_ = ml::load_classifier(j.at("classifier"));
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
