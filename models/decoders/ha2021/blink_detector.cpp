#include "models/decoders/ha2021/blink_detector.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "models/decoders/preprocessor.hpp"
#include "models/dsp/cwt.hpp"
#include "models/dsp/find_peaks.hpp"
#include "models/dsp/sos_filtfilt.hpp"

namespace bcisim::decoders::ha2021 {

namespace {

constexpr const char* kWho = "ha2021 blink detector";

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(std::string(kWho) + ": " + what); }

void check_options(const BlinkDetectorOptions& o) {
  check_filter(o.filter, {dsp::BandType::kBandpass, o.low_hz, o.high_hz}, o.fs_hz, kWho);
  if (!(o.window_s > 0.0)) fail("window_s must be > 0");
  if (o.channel.empty()) fail("no channel");
  if (o.blink_count < 1) fail("blink_count must be >= 1");
  if (!(o.min_interval_s >= 0.0 && o.min_interval_s < o.max_interval_s)) fail("intervals must satisfy 0 <= min < max");
  if (!(o.threshold_fraction > 0.0)) fail("threshold_fraction must be > 0");
  if (!(o.min_peak_distance_s >= 0.0)) fail("min_peak_distance_s must be >= 0");
  if (!(o.min_prominence_fraction >= 0.0)) fail("min_prominence_fraction must be >= 0");
  if (o.cwt_fallback && o.cwt_scales_s.empty()) fail("the CWT fallback needs at least one scale");
  if (!(o.cwt_edge_guard_scales >= 0.0)) fail("cwt_edge_guard_scales must be >= 0");
  if (!(o.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
}

// The outcome of steps (1)-(2) on one signal (band-passed FPz or its CWT).
struct Stage {
  std::vector<Eigen::Index> peaks;  // peaks at or above the threshold
  std::vector<double> heights;
  bool triple = false;              // exactly blink_count of them, every interval inside the range
};

// The `count` highest local maxima at least `distance_samples` apart (calibration blinks).
std::vector<double> highest_peaks(const Eigen::Ref<const Eigen::VectorXd>& signal, int count, double distance_samples) {
  dsp::FindPeaksOptions o;
  o.distance_samples = std::max(1.0, distance_samples);
  std::vector<double> heights = dsp::find_peaks(signal, o).heights;
  std::sort(heights.begin(), heights.end(), std::greater<>());
  if (heights.size() > static_cast<std::size_t>(count)) heights.resize(static_cast<std::size_t>(count));
  return heights;
}

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }

}  // namespace

BlinkDetector::BlinkDetector() : BlinkDetector(BlinkDetectorOptions{}) {}

BlinkDetector::BlinkDetector(const BlinkDetectorOptions& options) : options_(options) {
  check_options(options_);
  spec_ = make_spec(options_.filter, {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz}, {options_.channel});
  sos_ = design_band(spec_, options_.fs_hz);
  for (const double scale_s : options_.cwt_scales_s) {
    const double a = scale_s * options_.fs_hz;
    // pywt's limit (dsp::cwt): a scale whose filter has a single tap cannot be transformed.
    if (!(a > 0.0) || dsp::cwt_integrated_wavelet_taps(a).size() < 2) fail("CWT scales must be > 1/16 sample and finite");
    cwt_scales_samples_.push_back(a);
  }
  if (!cwt_scales_samples_.empty()) {
    const double largest = *std::max_element(cwt_scales_samples_.begin(), cwt_scales_samples_.end());
    cwt_edge_guard_samples_ = static_cast<Eigen::Index>(std::ceil(options_.cwt_edge_guard_scales * largest));
  }
}

void BlinkDetector::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != 1 || window.cols() < 3) {
    fail("window must be 1 x (>= 3) samples, got " + std::to_string(window.rows()) + " x " + std::to_string(window.cols()));
  }
}

Eigen::MatrixXd BlinkDetector::filter_window(const Eigen::MatrixXd& raw_window) const {
  if (raw_window.rows() != 1) fail("raw window must be one row (FPz)");
  return dsp::sosfiltfilt_rows(sos_, raw_window);
}

Eigen::VectorXd BlinkDetector::cwt_signal(const Eigen::Ref<const Eigen::VectorXd>& filtered) const {
  if (cwt_scales_samples_.empty()) fail("no CWT scale");
  return dsp::cwt(filtered, cwt_scales_samples_).colwise().mean().transpose();
}

void BlinkDetector::set_calibration(double mean_peak_uv, double mean_cwt_peak) {
  if (!(mean_peak_uv > 0.0 && mean_cwt_peak > 0.0)) fail("calibration amplitudes must be > 0");
  calibration_ = {mean_peak_uv, options_.threshold_fraction * mean_peak_uv, mean_cwt_peak,
                  options_.threshold_fraction * mean_cwt_peak};
}

void BlinkDetector::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic*/) {
  std::vector<double> heights;
  std::vector<double> cwt_heights;
  const double one_blink_samples = options_.min_interval_s * options_.fs_hz;
  for (const Epoch& e : epochs) {
    if (e.label != 1) continue;
    check_window(e.data);
    const Eigen::VectorXd x = e.data.row(0).transpose();
    const std::vector<double> h = highest_peaks(x, options_.blink_count, one_blink_samples);
    heights.insert(heights.end(), h.begin(), h.end());
    if (!cwt_scales_samples_.empty()) {
      const std::vector<double> c = highest_peaks(cwt_signal(x), options_.blink_count, one_blink_samples);
      cwt_heights.insert(cwt_heights.end(), c.begin(), c.end());
    }
  }
  if (heights.empty()) fail("calibration needs epochs of label 1 (deliberate blinks) with peaks");
  // Without CWT scales the fallback is off and its threshold unused: keep it positive.
  const double mean_cwt = cwt_heights.empty() ? 1.0 : mean_of(cwt_heights);
  set_calibration(mean_of(heights), mean_cwt);
}

BlinkDetection BlinkDetector::detect(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error(std::string(kWho) + ": detect() before calibrate()");
  check_window(window);
  // Steps (1)-(2) on one signal with one threshold.
  // Peaks within guard_samples of either end are dropped first (the CWT's cone of influence).
  const auto screen = [this](const Eigen::Ref<const Eigen::VectorXd>& signal, double threshold, Eigen::Index guard_samples) {
    dsp::FindPeaksOptions o;
    o.height_min = threshold;
    if (options_.min_peak_distance_s > 0.0) o.distance_samples = std::max(1.0, options_.min_peak_distance_s * options_.fs_hz);
    if (options_.min_prominence_fraction > 0.0) o.prominence_min = options_.min_prominence_fraction * threshold;
    const dsp::PeakSet found = dsp::find_peaks(signal, o);
    Stage s;
    for (std::size_t i = 0; i < found.peaks.size(); ++i) {
      if (found.peaks[i] < guard_samples || found.peaks[i] >= signal.size() - guard_samples) continue;
      s.peaks.push_back(found.peaks[i]);
      s.heights.push_back(found.heights[i]);
    }
    s.triple = s.peaks.size() == static_cast<std::size_t>(options_.blink_count);
    for (std::size_t i = 1; s.triple && i < s.peaks.size(); ++i) {
      const double interval_s = static_cast<double>(s.peaks[i] - s.peaks[i - 1]) / options_.fs_hz;
      s.triple = interval_s > options_.min_interval_s && interval_s < options_.max_interval_s;
    }
    return s;
  };
  const Eigen::VectorXd x = window.row(0).transpose();
  BlinkDetection d;
  Stage stage = screen(x, calibration_.threshold_uv, 0);
  d.peaks_above_threshold = static_cast<int>(stage.peaks.size());
  double threshold = calibration_.threshold_uv;
  if (!stage.triple && options_.cwt_fallback) {
    Stage from_cwt = screen(cwt_signal(x), calibration_.cwt_threshold, cwt_edge_guard_samples_);
    d.cwt_peaks_above_threshold = static_cast<int>(from_cwt.peaks.size());
    if (from_cwt.triple) {
      stage = std::move(from_cwt);
      threshold = calibration_.cwt_threshold;
      d.from_cwt = true;
    }
  }
  d.detected = stage.triple;
  d.peak_samples = stage.peaks;
  for (const Eigen::Index p : d.peak_samples) d.peak_times_s.push_back(static_cast<double>(p) / options_.fs_hz);
  if (d.detected) d.score = *std::min_element(stage.heights.begin(), stage.heights.end()) / threshold;
  return d;
}

Decision BlinkDetector::decode(const Eigen::MatrixXd& window) const {
  if (!finite_window(window)) return rejected_window();
  const BlinkDetection d = detect(window);
  return {d.detected ? 1 : 0, d.score};
}

nlohmann::json to_json(const BlinkDetectorOptions& o) {
  return {{"fs_hz", o.fs_hz},
          {"window_s", o.window_s},
          {"channel", o.channel},
          {"low_hz", o.low_hz},
          {"high_hz", o.high_hz},
          {"filter", to_json(o.filter)},
          {"blink_count", o.blink_count},
          {"min_interval_s", o.min_interval_s},
          {"max_interval_s", o.max_interval_s},
          {"threshold_fraction", o.threshold_fraction},
          {"min_peak_distance_s", o.min_peak_distance_s},
          {"min_prominence_fraction", o.min_prominence_fraction},
          {"cwt_fallback", o.cwt_fallback},
          {"cwt_scales_s", o.cwt_scales_s},
          {"cwt_edge_guard_scales", o.cwt_edge_guard_scales},
          {"processing_time_s", o.processing_time_s}};
}

BlinkDetectorOptions blink_detector_options_from_json(const nlohmann::json& j) {
  BlinkDetectorOptions o;
  o.fs_hz = j.at("fs_hz").get<double>();
  o.window_s = j.at("window_s").get<double>();
  o.channel = j.at("channel").get<std::string>();
  o.low_hz = j.at("low_hz").get<double>();
  o.high_hz = j.at("high_hz").get<double>();
  o.filter = elliptic_filter_from_json(j.at("filter"));
  o.blink_count = j.at("blink_count").get<int>();
  o.min_interval_s = j.at("min_interval_s").get<double>();
  o.max_interval_s = j.at("max_interval_s").get<double>();
  o.threshold_fraction = j.at("threshold_fraction").get<double>();
  o.min_peak_distance_s = j.at("min_peak_distance_s").get<double>();
  o.min_prominence_fraction = j.at("min_prominence_fraction").get<double>();
  o.cwt_fallback = j.at("cwt_fallback").get<bool>();
  o.cwt_scales_s = j.at("cwt_scales_s").get<std::vector<double>>();
  o.cwt_edge_guard_scales = j.at("cwt_edge_guard_scales").get<double>();
  o.processing_time_s = j.at("processing_time_s").get<double>();
  return o;
}

nlohmann::json BlinkDetector::to_json() const {
  nlohmann::json j{{"name", kName}, {"options", ha2021::to_json(options_)}, {"calibration", nullptr}};
  if (calibrated()) {
    j["calibration"] = {{"mean_peak_uv", calibration_.mean_peak_uv}, {"mean_cwt_peak", calibration_.mean_cwt_peak}};
  }
  return j;
}

void BlinkDetector::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  BlinkDetector loaded(blink_detector_options_from_json(j.at("options")));  // validates the options
  if (const nlohmann::json& c = j.at("calibration"); !c.is_null()) {
    loaded.set_calibration(c.at("mean_peak_uv").get<double>(), c.at("mean_cwt_peak").get<double>());
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders::ha2021
