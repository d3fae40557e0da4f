#include "models/decoders/rakshit2020/mi_decoder.hpp"

#include <cmath>
#include <stdexcept>

#include "models/dsp/hilbert.hpp"
#include "models/dsp/iir_design.hpp"
#include "models/dsp/sos_filtfilt.hpp"
#include "models/ml/classifier_factory.hpp"
#include "models/ml/json_matrix.hpp"

namespace bcisim::decoders {

std::string to_string(MiVariant v) {
  switch (v) {
    case MiVariant::kClassical: return "classical";
    case MiVariant::kFilterBank: return "filter_bank";
    case MiVariant::kMagnitudePhase: return "magnitude_phase";
  }
  return "magnitude_phase";
}

MiVariant mi_variant_from_string(const std::string& s) {
  if (s == "classical") return MiVariant::kClassical;
  if (s == "filter_bank") return MiVariant::kFilterBank;
  if (s == "magnitude_phase") return MiVariant::kMagnitudePhase;
  throw std::invalid_argument("unknown MI variant '" + s + "' (classical, filter_bank, magnitude_phase)");
}

namespace {

nlohmann::json options_to_json(const MiDecoderOptions& o) {
  nlohmann::json bands = nlohmann::json::array();
  for (const auto& [lo, hi] : o.fb_bands_hz) bands.push_back({lo, hi});
  return {{"variant", to_string(o.variant)},
          {"csp_pairs", o.csp_pairs},
          {"csp_shrinkage", o.csp_shrinkage},
          {"window_s", o.window_s},
          {"fs_hz", o.fs_hz},
          {"analysis_s", o.analysis_s},
          {"processing_time_s", o.processing_time_s},
          {"classifier", o.classifier},
          {"fb_bands_hz", bands},
          {"fb_filter_order_n", o.fb_filter_order_n},
          {"fb_mibif_k", o.fb_mibif_k},
          {"stage1_uses_direction_features", o.stage1_uses_direction_features},
          {"screening", to_json(o.screening)}};
}

MiDecoderOptions options_from_json(const nlohmann::json& j) {
  MiDecoderOptions o;
  o.variant = mi_variant_from_string(j.at("variant").get<std::string>());
  o.csp_pairs = j.at("csp_pairs").get<int>();
  o.csp_shrinkage = j.at("csp_shrinkage").get<double>();
  o.window_s = j.at("window_s").get<double>();
  o.fs_hz = j.at("fs_hz").get<double>();
  o.analysis_s = j.at("analysis_s").get<double>();
  o.processing_time_s = j.at("processing_time_s").get<double>();
  o.classifier = j.at("classifier").get<std::string>();
  o.fb_bands_hz.clear();
  for (const auto& b : j.at("fb_bands_hz")) o.fb_bands_hz.emplace_back(b.at(0).get<double>(), b.at(1).get<double>());
  o.fb_filter_order_n = j.at("fb_filter_order_n").get<int>();
  o.fb_mibif_k = j.at("fb_mibif_k").get<int>();
  o.stage1_uses_direction_features = j.at("stage1_uses_direction_features").get<bool>();
  o.screening = gaussian_screening_from_json(j.at("screening"));
  return o;
}

Eigen::VectorXd concat(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd out(a.size() + b.size());
  out << a, b;
  return out;
}

}  // namespace

MiDecoder::MiDecoder(MiDecoderOptions options) : options_(std::move(options)) {
  spec_.common_average_reference = true;
  spec_.band = dsp::BandSpec{dsp::BandType::kBandpass, 8.0, 24.0};  // Section III.C.1
  spec_.order_n = 3;                                                // 6th-order elliptic
  spec_.passband_ripple_db = 1.0;
  spec_.stopband_attenuation_db = 60.0;
  spec_.channels = {"C3", "C4", "Cz", "P3", "P4", "Pz"};
  if (options_.csp_pairs < 1 || 2 * options_.csp_pairs > static_cast<int>(spec_.channels.size()))
    throw std::invalid_argument("MiDecoder: csp_pairs must be in [1, 3]");
  if (!(options_.window_s > 0.0)) throw std::invalid_argument("MiDecoder: window_s must be > 0");
  if (!(options_.fs_hz > 0.0)) throw std::invalid_argument("MiDecoder: fs_hz must be > 0");
  if (options_.variant == MiVariant::kFilterBank && options_.fb_bands_hz.empty())
    throw std::invalid_argument("MiDecoder: filter bank needs at least one band");
  (void)ml::make_classifier(classifier_name());  // validates the name early
}

std::string MiDecoder::classifier_name() const {
  if (!options_.classifier.empty()) return options_.classifier;
  return options_.variant == MiVariant::kFilterBank ? "lda" : "svc";
}

void MiDecoder::design_filter_bank() {
  bank_.clear();
  if (options_.variant != MiVariant::kFilterBank) return;
  for (const auto& [lo, hi] : options_.fb_bands_hz)
    bank_.push_back(dsp::design_butter(options_.fb_filter_order_n, dsp::BandSpec{dsp::BandType::kBandpass, lo, hi}, fs_hz_));
}

MiDecoder::Prepared MiDecoder::prepare(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(spec_.channels.size()) || window.cols() != window_samples_)
    throw std::invalid_argument("MiDecoder: window must be " + std::to_string(spec_.channels.size()) + " x " +
                                std::to_string(window_samples_));
  const Eigen::Index n = analysis_samples_;
  const Eigen::Index start = window.cols() - n;
  Prepared p;
  switch (options_.variant) {
    case MiVariant::kClassical: p.bands.push_back(window.rightCols(n)); break;
    case MiVariant::kFilterBank:
      for (const auto& sos : bank_) p.bands.push_back(dsp::sosfiltfilt_rows(sos, window).rightCols(n));
      break;
    case MiVariant::kMagnitudePhase: p.analytic = dsp::analytic_signal_rows(window).middleCols(start, n); break;
  }
  return p;
}

Eigen::VectorXd MiDecoder::own_features(const Prepared& p, int stage) const {
  const Stage& s = stages_[stage];
  if (options_.variant == MiVariant::kMagnitudePhase) return s.mpcsp.features(p.analytic);
  Eigen::VectorXd all(static_cast<Eigen::Index>(2 * options_.csp_pairs * p.bands.size()));
  for (std::size_t b = 0; b < p.bands.size(); ++b)
    all.segment(static_cast<Eigen::Index>(b) * 2 * options_.csp_pairs, 2 * options_.csp_pairs) = s.csp[b].features(p.bands[b]);
  if (s.selected.empty()) return all;
  Eigen::VectorXd picked(static_cast<Eigen::Index>(s.selected.size()));
  for (std::size_t k = 0; k < s.selected.size(); ++k) picked(static_cast<Eigen::Index>(k)) = all(s.selected[k]);
  return picked;
}

Eigen::VectorXd MiDecoder::features(const Prepared& p, int stage) const {
  if (stage == 0 && options_.stage1_uses_direction_features) return concat(own_features(p, 0), own_features(p, 1));
  return own_features(p, stage);
}

// Spatial filters (and MIBIF selection) of one stage; y: binary 1 (class a) / 0 (class b).
void MiDecoder::fit_spatial(const std::vector<Prepared>& prepared, const std::vector<int>& y, int stage) {
  Stage& s = stages_[stage];
  const int m = options_.csp_pairs;
  s.csp.clear();
  s.selected.clear();
  if (options_.variant == MiVariant::kMagnitudePhase) {
    std::vector<Eigen::MatrixXcd> a, b;
    for (std::size_t i = 0; i < prepared.size(); ++i) (y[i] == 1 ? a : b).push_back(prepared[i].analytic);
    s.mpcsp.fit(a, b, m, options_.csp_shrinkage);
    return;
  }
  const std::size_t n_bands = prepared.front().bands.size();
  for (std::size_t band = 0; band < n_bands; ++band) {
    std::vector<Eigen::MatrixXd> a, b;
    for (std::size_t i = 0; i < prepared.size(); ++i) (y[i] == 1 ? a : b).push_back(prepared[i].bands[band]);
    Csp csp;
    csp.fit(a, b, m, options_.csp_shrinkage);
    s.csp.push_back(std::move(csp));
  }
  if (options_.variant == MiVariant::kFilterBank) {
    Eigen::MatrixXd x(static_cast<Eigen::Index>(prepared.size()), static_cast<Eigen::Index>(2 * m * n_bands));
    for (std::size_t i = 0; i < prepared.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = own_features(prepared[i], stage).transpose();
    s.selected = mibif_select(x, y, options_.fb_mibif_k, m);
  }
}

void MiDecoder::calibrate(const std::vector<Epoch>& all_epochs, kernel::RandomStream& rng) {
  (void)rng;
  if (all_epochs.empty()) throw std::invalid_argument("MiDecoder::calibrate: no epochs");
  // The window is as long as the calibration epochs (1 s offline; online.window in the loop).
  window_samples_ = all_epochs.front().data.cols();
  fs_hz_ = options_.fs_hz;
  const double window_s = static_cast<double>(window_samples_) / fs_hz_;
  // Eq. (1): only the instances close to their class's average ERD/ERS trace train the decoder.
  ScreeningReport screening;
  const std::vector<Epoch> epochs = screen_training_epochs(all_epochs, options_.screening, fs_hz_, &screening);
  const bool whole = options_.analysis_s <= 0.0 || options_.analysis_s >= window_s;
  analysis_samples_ = whole ? window_samples_ : static_cast<Eigen::Index>(std::lround(options_.analysis_s * fs_hz_));
  if (analysis_samples_ < 2) throw std::invalid_argument("MiDecoder: analysis_s is shorter than two samples");
  design_filter_bank();

  std::vector<Prepared> all;
  all.reserve(epochs.size());
  for (const auto& e : epochs) {
    if (e.label < 0 || e.label > 2) throw std::invalid_argument("MiDecoder::calibrate: labels must be 0, 1, 2");
    all.push_back(prepare(e.data));
  }
  // Stage 2 (index 1) first: stage 1 may use its features. Class a = left (1), b = right (2).
  std::vector<Prepared> mi;
  std::vector<int> y_dir_binary, y_dir;
  std::vector<int> y_presence;
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    y_presence.push_back(epochs[i].label != 0 ? 1 : 0);
    if (epochs[i].label == 0) continue;
    mi.push_back(all[i]);
    y_dir_binary.push_back(epochs[i].label == 1 ? 1 : 0);
    y_dir.push_back(epochs[i].label);
  }
  int n_left = 0;
  for (int v : y_dir_binary) n_left += v;
  if (n_left == 0 || n_left == static_cast<int>(mi.size()) || mi.size() == epochs.size())
    throw std::invalid_argument("MiDecoder::calibrate: epochs of labels 0, 1 and 2 are all needed");
  fit_spatial(mi, y_dir_binary, 1);
  fit_spatial(all, y_presence, 0);  // class a = MI present, b = absent

  for (int stage = 0; stage < 2; ++stage) {
    const std::vector<Prepared>& data = stage == 0 ? all : mi;
    const std::vector<int>& y = stage == 0 ? y_presence : y_dir;
    const Eigen::Index d = features(data.front(), stage).size();
    Eigen::MatrixXd x(static_cast<Eigen::Index>(data.size()), d);
    for (std::size_t i = 0; i < data.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = features(data[i], stage).transpose();
    Stage& s = stages_[stage];
    const Eigen::MatrixXd z = s.scaler.fit_transform(x);
    s.classifier = ml::make_classifier(classifier_name());
    s.classifier->fit(z, y);
  }
  screening_ = std::move(screening);  // reported once the calibration has succeeded
}

Eigen::VectorXd MiDecoder::stage_features(const Eigen::MatrixXd& window, int stage) const {
  if (!calibrated()) throw std::logic_error("MiDecoder: not calibrated");
  return features(prepare(window), stage);
}

int MiDecoder::direction(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("MiDecoder::direction: not calibrated");
  const Stage& s = stages_[1];
  return s.classifier->predict(s.scaler.transform(features(prepare(window), 1).transpose())).front();
}

Decision MiDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("MiDecoder::decode: not calibrated");
  const Prepared p = prepare(window);  // checks the shape first
  if (!finite_window(window)) return rejected_window();
  Decision d;
  for (int stage = 0; stage < 2; ++stage) {
    const Stage& s = stages_[stage];
    const Eigen::MatrixXd z = s.scaler.transform(features(p, stage).transpose());
    const int label = s.classifier->predict(z).front();
    double score = s.classifier->decision_function(z)(0, 0);  // positive: classes()[1]
    if (label == s.classifier->classes()[0]) score = -score;
    d.score = score;
    if (stage == 0 && label == 0) return d;  // no MI
    d.label = label;
  }
  return d;
}

nlohmann::json MiDecoder::to_json() const {
  nlohmann::json j{{"name", kName}, {"options", options_to_json(options_)}};
  if (!calibrated()) return j;
  j["fs_hz"] = fs_hz_;
  j["window_samples"] = window_samples_;
  j["analysis_samples"] = analysis_samples_;
  j["screening"] = decoders::to_json(screening_);
  nlohmann::json stages = nlohmann::json::array();
  for (const Stage& s : stages_) {
    nlohmann::json js{{"selected", s.selected}, {"scaler", s.scaler.to_json()}, {"classifier", s.classifier->to_json()}};
    if (options_.variant == MiVariant::kMagnitudePhase) {
      js["mpcsp"] = s.mpcsp.to_json();
    } else {
      nlohmann::json csps = nlohmann::json::array();
      for (const Csp& c : s.csp) csps.push_back(c.to_json());
      js["csp"] = csps;
    }
    stages.push_back(js);
  }
  j["stages"] = stages;
  return j;
}

void MiDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) throw std::invalid_argument("MiDecoder::load_json: not an MI model");
  MiDecoder fresh(options_from_json(j.at("options")));
  if (j.contains("stages")) {
    fresh.fs_hz_ = j.at("fs_hz").get<double>();
    fresh.window_samples_ = j.at("window_samples").get<Eigen::Index>();
    fresh.analysis_samples_ = j.at("analysis_samples").get<Eigen::Index>();
    const nlohmann::json& sr = j.at("screening");
    fresh.screening_.labels = sr.at("labels").get<std::vector<int>>();
    fresh.screening_.total = sr.at("total").get<std::vector<std::size_t>>();
    fresh.screening_.kept = sr.at("kept").get<std::vector<std::size_t>>();
    fresh.design_filter_bank();
    for (int stage = 0; stage < 2; ++stage) {
      const nlohmann::json& js = j.at("stages").at(static_cast<std::size_t>(stage));
      Stage& s = fresh.stages_[stage];
      s.selected = js.at("selected").get<std::vector<int>>();
      s.scaler = ml::StandardScaler::from_json(js.at("scaler"));
      s.classifier = ml::load_classifier(js.at("classifier"));
      if (js.contains("mpcsp")) s.mpcsp.load_json(js.at("mpcsp"));
      if (js.contains("csp"))
        for (const auto& c : js.at("csp")) {
          Csp csp;
          csp.load_json(c);
          s.csp.push_back(std::move(csp));
        }
    }
  }
  *this = std::move(fresh);
}

}  // namespace bcisim::decoders
