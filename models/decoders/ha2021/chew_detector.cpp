#include "models/decoders/ha2021/chew_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "models/decoders/preprocessor.hpp"
#include "models/dsp/moving_average.hpp"
#include "models/dsp/sos_filtfilt.hpp"

namespace bcisim::decoders::ha2021 {

namespace {

constexpr const char* kWho = "ha2021 chew detector";

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(std::string(kWho) + ": " + what); }

void check_options(const ChewDetectorOptions& o) {
  if (o.channels.empty()) fail("no channels");
  check_filter(o.filter, {dsp::BandType::kHighpass, o.highpass_hz, 0.0}, o.fs_hz, kWho);
  if (!(o.window_s > 0.0)) fail("window_s must be > 0");
  if (!(o.first_average_s > 0.0 && o.second_average_s > 0.0)) fail("moving-average lengths must be > 0");
  if (!(o.threshold_fraction > 0.0)) fail("threshold_fraction must be > 0");
  if (!(o.min_active_s > 0.0)) fail("min_active_s must be > 0");
  if (!(o.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
}

int samples_of(double seconds, double fs_hz) { return std::max(1, static_cast<int>(std::lround(seconds * fs_hz))); }

}  // namespace

ChewDetector::ChewDetector() : ChewDetector(ChewDetectorOptions{}) {}

ChewDetector::ChewDetector(const ChewDetectorOptions& options) : options_(options) {
  check_options(options_);
  spec_ = make_spec(options_.filter, {dsp::BandType::kHighpass, options_.highpass_hz, 0.0}, options_.channels);
  sos_ = design_band(spec_, options_.fs_hz);
}

int ChewDetector::first_average_samples() const { return samples_of(options_.first_average_s, options_.fs_hz); }
int ChewDetector::second_average_samples() const { return samples_of(options_.second_average_s, options_.fs_hz); }
int ChewDetector::required_samples() const { return samples_of(options_.min_active_s, options_.fs_hz); }

void ChewDetector::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size()) || window.cols() < 2) {
    fail("window must be " + std::to_string(options_.channels.size()) + " x (>= 2) samples, got " +
         std::to_string(window.rows()) + " x " + std::to_string(window.cols()));
  }
}

Eigen::MatrixXd ChewDetector::filter_window(const Eigen::MatrixXd& raw_window) const {
  if (raw_window.rows() != static_cast<Eigen::Index>(options_.channels.size())) fail("raw window has the wrong row count");
  return dsp::sosfiltfilt_rows(sos_, raw_window);
}

Eigen::VectorXd ChewDetector::envelope(const Eigen::MatrixXd& window) const {
  check_window(window);
  const Eigen::Index n = window.cols();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n - 1);
  for (Eigen::Index c = 0; c < window.rows(); ++c) {
    const Eigen::VectorXd rectified = window.row(c).transpose().cwiseAbs();
    const Eigen::VectorXd smoothed = dsp::moving_average(rectified, first_average_samples());  // step (1)
    const Eigen::VectorXd slope = (smoothed.tail(n - 1) - smoothed.head(n - 1)) * options_.fs_hz;  // step (2), uV/s
    sum += dsp::moving_average(slope.cwiseAbs(), second_average_samples());                     // step (3)
  }
  return sum / static_cast<double>(window.rows());
}

void ChewDetector::set_calibration(double median_envelope_uv_per_s) {
  if (!(median_envelope_uv_per_s > 0.0)) fail("the calibration median must be > 0");
  calibration_ = {median_envelope_uv_per_s, options_.threshold_fraction * median_envelope_uv_per_s};
}

void ChewDetector::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic*/) {
  std::vector<double> pooled;
  for (const Epoch& e : epochs) {
    if (e.label != 1) continue;
    const Eigen::VectorXd env = envelope(e.data);
    pooled.insert(pooled.end(), env.data(), env.data() + env.size());
  }
  if (pooled.empty()) fail("calibration needs epochs of label 1 (chewing)");
  // The median of the pooled samples (the mean of the two middle ones for an even count).
  const std::size_t mid = pooled.size() / 2;
  std::nth_element(pooled.begin(), pooled.begin() + static_cast<std::ptrdiff_t>(mid), pooled.end());
  double median = pooled[mid];
  if (pooled.size() % 2 == 0) {
    median = 0.5 * (median + *std::max_element(pooled.begin(), pooled.begin() + static_cast<std::ptrdiff_t>(mid)));
  }
  set_calibration(median);
}

ChewDetection ChewDetector::detect(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error(std::string(kWho) + ": detect() before calibrate()");
  const Eigen::VectorXd env = envelope(window);
  ChewDetection d;
  d.active_samples = static_cast<int>((env.array() > calibration_.threshold_uv_per_s).count());  // step (4)
  d.required_samples = required_samples();
  d.detected = d.active_samples > d.required_samples;
  d.score = static_cast<double>(d.active_samples) / static_cast<double>(d.required_samples);
  return d;
}

Decision ChewDetector::decode(const Eigen::MatrixXd& window) const {
  if (!finite_window(window)) return rejected_window();
  const ChewDetection d = detect(window);
  return {d.detected ? 1 : 0, d.score};
}

nlohmann::json to_json(const ChewDetectorOptions& o) {
  return {{"fs_hz", o.fs_hz},
          {"window_s", o.window_s},
          {"channels", o.channels},
          {"highpass_hz", o.highpass_hz},
          {"filter", to_json(o.filter)},
          {"first_average_s", o.first_average_s},
          {"second_average_s", o.second_average_s},
          {"threshold_fraction", o.threshold_fraction},
          {"min_active_s", o.min_active_s},
          {"processing_time_s", o.processing_time_s}};
}

ChewDetectorOptions chew_detector_options_from_json(const nlohmann::json& j) {
  ChewDetectorOptions o;
  o.fs_hz = j.at("fs_hz").get<double>();
  o.window_s = j.at("window_s").get<double>();
  o.channels = j.at("channels").get<std::vector<std::string>>();
  o.highpass_hz = j.at("highpass_hz").get<double>();
  o.filter = elliptic_filter_from_json(j.at("filter"));
  o.first_average_s = j.at("first_average_s").get<double>();
  o.second_average_s = j.at("second_average_s").get<double>();
  o.threshold_fraction = j.at("threshold_fraction").get<double>();
  o.min_active_s = j.at("min_active_s").get<double>();
  o.processing_time_s = j.at("processing_time_s").get<double>();
  return o;
}

nlohmann::json ChewDetector::to_json() const {
  nlohmann::json j{{"name", kName}, {"options", ha2021::to_json(options_)}, {"calibration", nullptr}};
  if (calibrated()) j["calibration"] = {{"median_envelope_uv_per_s", calibration_.median_envelope_uv_per_s}};
  return j;
}

void ChewDetector::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  ChewDetector loaded(chew_detector_options_from_json(j.at("options")));  // validates the options
  if (const nlohmann::json& c = j.at("calibration"); !c.is_null()) {
    loaded.set_calibration(c.at("median_envelope_uv_per_s").get<double>());
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders::ha2021
