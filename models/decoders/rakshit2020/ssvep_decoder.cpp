#include "models/decoders/rakshit2020/ssvep_decoder.hpp"

#include <stdexcept>
#include <utility>

#include "models/ml/classifier_factory.hpp"
#include "models/ml/data_split.hpp"
#include "models/ml/linear_svm.hpp"
#include "models/ml/qda.hpp"

namespace bcisim::decoders {

namespace {

// Binary target of stage s for a calibration label, or -1 if the epoch does not take part.
int stage_target(int stage, int label) {
  switch (stage) {
    case 0: return label > 0 ? 1 : 0;                             // SSVEP present?
    case 1: return label > 0 ? (label == 1 ? 1 : 0) : -1;         // f1 or not (among present)
    default: return label >= 2 ? (label == 2 ? 1 : 0) : -1;       // f2 or f3
  }
}

// The stage classifier: the factory's defaults, except the options' C and QDA shrinkage.
std::unique_ptr<ml::Classifier> make_stage_classifier(const SsvepDecoderOptions& o) {
  if (o.classifier == ml::LinearSvm::kName) {
    ml::LinearSvmParams p;
    p.c = o.svm_c;
    return std::make_unique<ml::LinearSvm>(p);
  }
  if (o.classifier == ml::Qda::kName) {
    ml::QdaParams p;
    p.reg_param = o.qda_reg_param;
    return std::make_unique<ml::Qda>(p);
  }
  return ml::make_classifier(o.classifier);
}

}  // namespace

SsvepDecoder::SsvepDecoder() { update_spec(); }

SsvepDecoder::SsvepDecoder(const SsvepDecoderOptions& options) : options_(options) {
  ml::make_classifier(options_.classifier);  // validates the name early
  update_spec();
}

void SsvepDecoder::update_spec() {
  spec_ = PreprocessSpec{};
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
}

std::vector<int> SsvepDecoder::labels() const {
  std::vector<int> out{0};
  for (std::size_t i = 0; i < options_.features.stimulus_hz.size(); ++i) out.push_back(static_cast<int>(i) + 1);
  return out;
}

void SsvepDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& rng) {
  if (options_.features.stimulus_hz.size() != 3) {
    throw std::invalid_argument("ssvep decoder: the three-stage hierarchy needs exactly three stimulus frequencies");
  }
  if (epochs.empty()) throw std::invalid_argument("ssvep decoder: no calibration epochs");
  const auto rows = epochs.front().data.rows();
  const auto cols = epochs.front().data.cols();
  if (rows != static_cast<Eigen::Index>(options_.channels.size())) {
    throw std::invalid_argument("ssvep decoder: epochs must have one row per decoder channel");
  }
  const int d = ssvep_feature_count(options_.features, static_cast<int>(rows));
  Eigen::MatrixXd all(static_cast<Eigen::Index>(epochs.size()), d);
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    const Epoch& e = epochs[i];
    if (e.data.rows() != rows || e.data.cols() != cols) throw std::invalid_argument("ssvep decoder: epochs differ in shape");
    if (e.label < 0 || e.label > 3) throw std::invalid_argument("ssvep decoder: labels must be 0..3");
    all.row(static_cast<Eigen::Index>(i)) = ssvep_features(e.data, options_.features).transpose();
  }

  std::array<Stage, kStages> trained;
  for (int s = 0; s < kStages; ++s) {
    std::vector<int> idx;
    ml::Labels y;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      const int t = stage_target(s, epochs[i].label);
      if (t >= 0) {
        idx.push_back(static_cast<int>(i));
        y.push_back(t);
      }
    }
    if (ml::encode_labels(y).classes.size() != 2) {
      throw std::invalid_argument("ssvep decoder: stage " + std::to_string(s + 1) + " lacks one of its classes");
    }
    const Eigen::MatrixXd x = ml::take_rows(all, idx);
    Stage& st = trained[static_cast<std::size_t>(s)];
    // PSO on z-scored features, so that Obj1 / Obj2 (eq. 5-8) is not dominated by the features
    // with the largest spread; the selection is fitted on this stage's data only.
    if (options_.pso.min_features > 0 && options_.pso.min_features < d) {
      ml::StandardScaler pre;
      const ml::PsoResult r = ml::pso_select_features(pre.fit_transform(x), y, options_.pso, rng);
      st.selected = r.selected;
    } else {
      st.selected.resize(static_cast<std::size_t>(d));
      for (int i = 0; i < d; ++i) st.selected[static_cast<std::size_t>(i)] = i;
    }
    Eigen::MatrixXd xs(x.rows(), static_cast<Eigen::Index>(st.selected.size()));
    for (std::size_t k = 0; k < st.selected.size(); ++k) xs.col(static_cast<Eigen::Index>(k)) = x.col(st.selected[k]);
    st.classifier = make_stage_classifier(options_);
    st.classifier->fit(st.scaler.fit_transform(xs), y);
  }
  stages_ = std::move(trained);
  window_samples_ = static_cast<int>(cols);
  channels_ = static_cast<int>(rows);
}

double SsvepDecoder::stage_score(int s, const Eigen::VectorXd& features) const {
  const Stage& st = stages_[static_cast<std::size_t>(s)];
  Eigen::MatrixXd row(1, static_cast<Eigen::Index>(st.selected.size()));
  for (std::size_t k = 0; k < st.selected.size(); ++k) row(0, static_cast<Eigen::Index>(k)) = features(st.selected[k]);
  // Two classes {0, 1}: the single score column is that of class 1 (present / f1 / f2).
  return st.classifier->decision_function(st.scaler.transform(row))(0, 0);
}

Decision SsvepDecoder::decide(const Eigen::VectorXd& features) const {
  if (!calibrated()) throw std::logic_error("ssvep decoder: decide() before calibrate()");
  // Thresholds at 0 as Classifier::predict (score > 0 -> classes()[1]).
  const double s1 = stage_score(0, features);
  if (!(s1 > 0.0)) return {0, s1};
  const double s2 = stage_score(1, features);
  if (s2 > 0.0) return {1, s2};
  const double s3 = stage_score(2, features);
  if (s3 > 0.0) return {2, s3};
  return {3, -s3};
}

Decision SsvepDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("ssvep decoder: decode() before calibrate()");
  if (window.rows() != channels_ || window.cols() != window_samples_) {
    throw std::invalid_argument("ssvep decoder: window must be " + std::to_string(channels_) + " x " +
                                std::to_string(window_samples_) + " like the calibration epochs");
  }
  if (!finite_window(window)) return rejected_window();
  return decide(ssvep_features(window, options_.features));
}

nlohmann::json SsvepDecoder::to_json() const {
  const SsvepFeatureOptions& f = options_.features;
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"features",
                   {{"stimulus_hz", f.stimulus_hz}, {"harmonics", f.harmonics}, {"half_width_hz", f.half_width_hz},
                    {"step_hz", f.step_hz}, {"ar_order", f.ar_order}, {"fs_hz", f.fs_hz}}},
                  {"channels", options_.channels}, {"low_hz", options_.low_hz}, {"high_hz", options_.high_hz},
                  {"window_s", options_.window_s}, {"classifier", options_.classifier},
                  {"svm_c", options_.svm_c}, {"qda_reg_param", options_.qda_reg_param},
                  {"pso", ml::to_json(options_.pso)}, {"processing_time_s", options_.processing_time_s}};
  j["window_samples"] = window_samples_;
  j["channel_count"] = channels_;
  nlohmann::json stages = nlohmann::json::array();
  if (calibrated()) {
    for (const Stage& st : stages_) {
      stages.push_back({{"selected", st.selected}, {"scaler", st.scaler.to_json()}, {"classifier", st.classifier->to_json()}});
    }
  }
  j["stages"] = stages;
  return j;
}

void SsvepDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) throw std::invalid_argument("ssvep decoder: JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  const nlohmann::json& f = o.at("features");
  SsvepDecoderOptions opt;
  opt.features.stimulus_hz = f.at("stimulus_hz").get<std::vector<double>>();
  opt.features.harmonics = f.at("harmonics").get<int>();
  opt.features.half_width_hz = f.at("half_width_hz").get<double>();
  opt.features.step_hz = f.at("step_hz").get<double>();
  opt.features.ar_order = f.at("ar_order").get<int>();
  opt.features.fs_hz = f.at("fs_hz").get<double>();
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.classifier = o.at("classifier").get<std::string>();
  opt.svm_c = o.at("svm_c").get<double>();
  opt.qda_reg_param = o.at("qda_reg_param").get<double>();
  opt.pso = ml::pso_params_from_json(o.at("pso"));
  opt.processing_time_s = o.at("processing_time_s").get<double>();

  std::array<Stage, kStages> stages;
  const nlohmann::json& js = j.at("stages");
  const int window_samples = j.at("window_samples").get<int>();
  if (window_samples > 0) {
    if (js.size() != kStages) throw std::invalid_argument("ssvep decoder: JSON must hold three stages");
    for (std::size_t s = 0; s < kStages; ++s) {
      stages[s].selected = js[s].at("selected").get<std::vector<int>>();
      stages[s].scaler = ml::StandardScaler::from_json(js[s].at("scaler"));
      stages[s].classifier = ml::load_classifier(js[s].at("classifier"));
    }
  }
  options_ = std::move(opt);
  update_spec();
  stages_ = std::move(stages);
  window_samples_ = window_samples;
  channels_ = j.at("channel_count").get<int>();
}

}  // namespace bcisim::decoders
