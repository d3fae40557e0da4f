#include "models/decoders/ha2021/ssvep_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "models/decoders/preprocessor.hpp"
#include "models/dsp/sos_filtfilt.hpp"

namespace bcisim::decoders::ha2021 {

namespace {

constexpr const char* kWho = "ha2021 ssvep detector";

void check_options(const SsvepDetectorOptions& o) {
  if (o.channels.empty()) throw std::invalid_argument(std::string(kWho) + ": no channels");
  if (std::find(o.channels.begin(), o.channels.end(), o.reference_channel) != o.channels.end()) {
    throw std::invalid_argument(std::string(kWho) + ": the reference channel is one of the channels");
  }
  if (!(o.window_s > 0.0)) throw std::invalid_argument(std::string(kWho) + ": window_s must be > 0");
  check_filter(o.filter, {dsp::BandType::kBandpass, o.low_hz, o.high_hz}, o.fs_hz, kWho);
  if (o.delay_samples < 1) throw std::invalid_argument(std::string(kWho) + ": delay_samples must be >= 1");
  if (o.delay_copies < 0) throw std::invalid_argument(std::string(kWho) + ": delay_copies must be >= 0");
  if (!(o.processing_time_s >= 0.0)) throw std::invalid_argument(std::string(kWho) + ": processing_time_s must be >= 0");
}

}  // namespace

const char* ssvep_method_name(SsvepMethod method) {
  switch (method) {
    case SsvepMethod::kEmsi:
      return "emsi";
    case SsvepMethod::kMsi:
      return "msi";
    case SsvepMethod::kCca:
      return "cca";
  }
  return "emsi";
}

SsvepMethod ssvep_method_from(const std::string& name) {
  if (name == "emsi") return SsvepMethod::kEmsi;
  if (name == "msi") return SsvepMethod::kMsi;
  if (name == "cca") return SsvepMethod::kCca;
  throw std::invalid_argument(std::string(kWho) + ": unknown method '" + name + "' (emsi, msi, cca)");
}

SsvepDetector::SsvepDetector() : SsvepDetector(SsvepDetectorOptions{}) {}

SsvepDetector::SsvepDetector(const SsvepDetectorOptions& options) : options_(options) {
  check_options(options_);
  std::vector<std::string> rows = options_.channels;
  if (!options_.reference_channel.empty()) rows.push_back(options_.reference_channel);
  spec_ = make_spec(options_.filter, {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz}, std::move(rows));
  sos_ = design_band(spec_, options_.fs_hz);
  build_references(static_cast<int>(std::lround(options_.window_s * options_.fs_hz)));
}

void SsvepDetector::build_references(int samples) {
  const int embedded = samples - options_.delay_copies * options_.delay_samples;
  if (embedded < 2) throw std::invalid_argument(std::string(kWho) + ": the window is too short for the delay embedding");
  CcaReferences cca(options_.stimulus_hz, options_.harmonics, options_.fs_hz, samples);
  MsiReferences msi(options_.stimulus_hz, options_.harmonics, options_.fs_hz, samples);
  MsiReferences emsi(options_.stimulus_hz, options_.harmonics, options_.fs_hz, embedded);
  cca_references_ = std::move(cca);
  msi_references_ = std::move(msi);
  emsi_references_ = std::move(emsi);
  samples_ = samples;
}

int SsvepDetector::input_rows() const {
  return static_cast<int>(options_.channels.size()) + (options_.reference_channel.empty() ? 0 : 1);
}

std::vector<int> SsvepDetector::labels() const {
  std::vector<int> out;
  for (int k = 0; k <= static_cast<int>(options_.stimulus_hz.size()); ++k) out.push_back(k);
  return out;
}

void SsvepDetector::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != input_rows() || window.cols() != samples_) {
    throw std::invalid_argument(std::string(kWho) + ": window must be " + std::to_string(input_rows()) + " x " +
                                std::to_string(samples_) + ", got " + std::to_string(window.rows()) + " x " +
                                std::to_string(window.cols()));
  }
}

Eigen::MatrixXd SsvepDetector::filter_window(const Eigen::MatrixXd& raw_window) const {
  if (raw_window.rows() != input_rows()) throw std::invalid_argument(std::string(kWho) + ": raw window has the wrong row count");
  return dsp::sosfiltfilt_rows(sos_, raw_window);
}

Eigen::MatrixXd SsvepDetector::rereference(const Eigen::MatrixXd& window) const {
  const auto n = static_cast<Eigen::Index>(options_.channels.size());
  if (options_.reference_channel.empty()) return window.topRows(n);
  return window.topRows(n).rowwise() - window.row(n);
}

Eigen::VectorXd SsvepDetector::method_scores(const Eigen::MatrixXd& window, SsvepMethod method) const {
  check_window(window);
  const Eigen::MatrixXd x = rereference(window);
  switch (method) {
    case SsvepMethod::kEmsi:
      return msi_indices(delay_embed(x, options_.delay_samples, options_.delay_copies), emsi_references_);
    case SsvepMethod::kMsi:
      return msi_indices(x, msi_references_);
    case SsvepMethod::kCca:
      return cca_correlations(x, cca_references_);
  }
  throw std::logic_error("ha2021 ssvep detector: unknown method");
}

SsvepScores SsvepDetector::scores(const Eigen::MatrixXd& window) const {
  return {method_scores(window, SsvepMethod::kEmsi), method_scores(window, SsvepMethod::kMsi),
          method_scores(window, SsvepMethod::kCca)};
}

SsvepDetection SsvepDetector::choose(Eigen::VectorXd scores) const {
  SsvepDetection d;
  Eigen::Index best = 0;
  scores.maxCoeff(&best);  // first maximum
  double runner_up = -std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < scores.size(); ++k) {
    if (k != best) runner_up = std::max(runner_up, scores(k));
  }
  d.target = static_cast<int>(best) + 1;
  d.frequency_hz = options_.stimulus_hz[static_cast<std::size_t>(best)];
  d.score = scores(best);
  d.margin = scores.size() > 1 ? d.score - runner_up : 0.0;
  d.scores = std::move(scores);
  return d;
}

SsvepDetection SsvepDetector::detect(const Eigen::MatrixXd& window) const {
  return choose(method_scores(window, options_.method));
}

Decision SsvepDetector::decode(const Eigen::MatrixXd& window) const {
  if (!finite_window(window)) return rejected_window();
  const SsvepDetection d = detect(window);
  return {d.target, d.margin};
}

void SsvepDetector::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: training-free*/) {
  if (epochs.empty()) throw std::invalid_argument(std::string(kWho) + ": no calibration epochs");
  const Eigen::Index cols = epochs.front().data.cols();
  for (const Epoch& e : epochs) {
    if (e.data.rows() != input_rows() || e.data.cols() != cols) {
      throw std::invalid_argument(std::string(kWho) + ": calibration epochs must all be " + std::to_string(input_rows()) +
                                  " rows x one length");
    }
  }
  if (cols != samples_) build_references(static_cast<int>(cols));
}

nlohmann::json to_json(const SsvepDetectorOptions& o) {
  return {{"stimulus_hz", o.stimulus_hz},
          {"harmonics", o.harmonics},
          {"fs_hz", o.fs_hz},
          {"window_s", o.window_s},
          {"channels", o.channels},
          {"reference_channel", o.reference_channel},
          {"low_hz", o.low_hz},
          {"high_hz", o.high_hz},
          {"filter", to_json(o.filter)},
          {"method", ssvep_method_name(o.method)},
          {"delay_samples", o.delay_samples},
          {"delay_copies", o.delay_copies},
          {"processing_time_s", o.processing_time_s}};
}

SsvepDetectorOptions ssvep_detector_options_from_json(const nlohmann::json& j) {
  SsvepDetectorOptions o;
  o.stimulus_hz = j.at("stimulus_hz").get<std::vector<double>>();
  o.harmonics = j.at("harmonics").get<int>();
  o.fs_hz = j.at("fs_hz").get<double>();
  o.window_s = j.at("window_s").get<double>();
  o.channels = j.at("channels").get<std::vector<std::string>>();
  o.reference_channel = j.at("reference_channel").get<std::string>();
  o.low_hz = j.at("low_hz").get<double>();
  o.high_hz = j.at("high_hz").get<double>();
  o.filter = elliptic_filter_from_json(j.at("filter"));
  o.method = ssvep_method_from(j.at("method").get<std::string>());
  o.delay_samples = j.at("delay_samples").get<int>();
  o.delay_copies = j.at("delay_copies").get<int>();
  o.processing_time_s = j.at("processing_time_s").get<double>();
  return o;
}

nlohmann::json SsvepDetector::to_json() const {
  // The references are a function of the options and the window length: rebuilt on load.
  return {{"name", kName}, {"options", ha2021::to_json(options_)}, {"window_samples", samples_}};
}

void SsvepDetector::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) throw std::invalid_argument(std::string(kWho) + ": JSON of another decoder");
  SsvepDetector loaded(ssvep_detector_options_from_json(j.at("options")));  // validates the options
  const int samples = j.at("window_samples").get<int>();
  if (samples != loaded.samples_) loaded.build_references(samples);
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders::ha2021
