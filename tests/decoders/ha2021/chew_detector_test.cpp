// The chewing-EMG detector (Ha 2021 Section 2.1.4; models/decoders/ha2021/chew_detector.hpp) on
// synthetic T7/T8: 12 uV of background EEG plus 2 uV of sensor noise, and chewing EMG of 40 uV
// RMS (the simulated profiles' default) in bursts. Calibrated on ten 4 s windows of chewing at
// 1.5 Hz with 45 % duty (the profiles' chewing rhythm), as the paper's 4 s chewing epochs.
#include <gtest/gtest.h>

#include <cmath>

#include <stdexcept>
#include <utility>
#include <vector>

#include "models/decoders/ha2021/chew_detector.hpp"
#include "tests/decoders/ha2021/ha2021_test_signals.hpp"

using namespace bcisim;
using decoders::Epoch;
using decoders::ha2021::ChewDetection;
using decoders::ha2021::ChewDetector;
using decoders::ha2021::ChewDetectorOptions;
namespace sig = decoders::ha2021::testing;

namespace {

// Raw channels x (window_s fs): background everywhere, EMG where the mask is on.
Eigen::MatrixXd raw_window(int channels, double fs_hz, const std::vector<bool>& chewing, kernel::RandomStream& rng) {
  const auto n = static_cast<Eigen::Index>(chewing.size());
  Eigen::MatrixXd w(channels, n);
  for (int c = 0; c < channels; ++c) {
    const Eigen::VectorXd eeg = sig::background_uv(n, fs_hz, 12.0, 2.0, rng);
    const Eigen::VectorXd emg = sig::emg_uv(n, 40.0, chewing, rng);
    w.row(c) = (eeg + emg).transpose();
  }
  return w;
}

std::vector<bool> rhythmic_chewing(double fs_hz, double window_s, double start_s, double duration_s) {
  return sig::chewing_mask(static_cast<Eigen::Index>(window_s * fs_hz), fs_hz, start_s, duration_s, 1.5, 0.45);
}

std::vector<bool> burst(double fs_hz, double window_s, double start_s, double duration_s) {
  return sig::chewing_mask(static_cast<Eigen::Index>(window_s * fs_hz), fs_hz, start_s, duration_s);
}

ChewDetector calibrated_detector(double fs_hz, std::vector<std::string> channels = {"T7", "T8"}) {
  ChewDetectorOptions o;
  o.fs_hz = fs_hz;
  o.channels = std::move(channels);
  ChewDetector det(o);
  auto rng = kernel::RandomStream::from_seed(39);
  const int rows = static_cast<int>(o.channels.size());
  std::vector<Epoch> epochs;
  for (int r = 0; r < 10; ++r) {
    epochs.push_back({det.filter_window(raw_window(rows, fs_hz, rhythmic_chewing(fs_hz, 4.0, 0.0, 4.0), rng)), 1, r});
    epochs.push_back({det.filter_window(raw_window(rows, fs_hz, burst(fs_hz, 4.0, 0.0, 0.0), rng)), 0, r});  // ignored
  }
  det.calibrate(epochs, rng);
  return det;
}

ChewDetection detect_raw(const ChewDetector& det, const Eigen::MatrixXd& raw) { return det.detect(det.filter_window(raw)); }

}  // namespace

TEST(ChewDetector, ThresholdIsHalfThePooledMedianEnvelope) {
  const ChewDetector det = calibrated_detector(512.0);
  EXPECT_DOUBLE_EQ(det.calibration().threshold_uv_per_s, 0.5 * det.calibration().median_envelope_uv_per_s);
  EXPECT_EQ(det.required_samples(), 1024);  // "greater than 1024 samples (2 s)" at 512 Hz
  EXPECT_EQ(det.first_average_samples(), 3);
  EXPECT_EQ(det.second_average_samples(), 256);
  // The envelope of a one-channel two-sample window is one value: |x1 - x0| fs, averaged.
  ChewDetectorOptions one;
  one.channels = {"T7"};
  one.first_average_s = 1.0 / 512.0;
  const ChewDetector plain(one);
  Eigen::MatrixXd w(1, 2);
  w << 1.0, 3.0;
  EXPECT_DOUBLE_EQ(plain.envelope(w)(0), 2.0 * 512.0);
}

// Issue 17: a NaN or an infinity in the window is no chewing and no NaN score; the chewing
// window around it is still detected (decoders::rejected_window()).
TEST(ChewDetector, ANonFiniteWindowIsRejectedNotDecided) {
  const ChewDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(41);
  const Eigen::MatrixXd sound = det.filter_window(raw_window(2, 512.0, rhythmic_chewing(512.0, 4.0, 0.0, 4.0), rng));
  ASSERT_EQ(det.decode(sound).label, 1);
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Eigen::MatrixXd w = sound;
    w(1, 1500) = bad;
    const decoders::Decision d = det.decode(w);
    EXPECT_TRUE(d.rejected) << bad;
    EXPECT_EQ(d.label, 0) << bad;
    EXPECT_EQ(d.score, 0.0) << bad;
  }
}

TEST(ChewDetector, ChewingForTwoAndAHalfSecondsIsDetectedAndForOneAndAHalfIsNot) {
  for (const double fs : {512.0, 128.0}) {
    const ChewDetector det = calibrated_detector(fs);
    auto rng = kernel::RandomStream::from_seed(40);
    for (int trial = 0; trial < 5; ++trial) {
      // Chewing as in calibration (1.5 Hz, 45 % duty), for 2.5 s and for 1.5 s of the 4 s window.
      const ChewDetection long_chew = detect_raw(det, raw_window(2, fs, rhythmic_chewing(fs, 4.0, 0.75, 2.5), rng));
      EXPECT_TRUE(long_chew.detected) << fs << " Hz: " << long_chew.active_samples << " of " << long_chew.required_samples;
      const ChewDetection short_chew = detect_raw(det, raw_window(2, fs, rhythmic_chewing(fs, 4.0, 1.25, 1.5), rng));
      EXPECT_FALSE(short_chew.detected) << fs << " Hz: " << short_chew.active_samples << " of " << short_chew.required_samples;
      // The qualifying time measures the chewing time: from T to T plus the 0.5 s of the second
      // moving average (which spreads each edge by up to a quarter second; ~0.35 s here).
      for (const auto& [d, chew_s] : {std::pair{long_chew, 2.5}, std::pair{short_chew, 1.5}}) {
        EXPECT_GE(d.active_samples / fs, chew_s) << fs << " Hz";
        EXPECT_LE(d.active_samples / fs, chew_s + 0.5) << fs << " Hz";
      }
      // Continuous bursts (a clench: twice the mean EMG power of the calibration's rhythmic
      // chewing) reach a little further past their edges and are still told apart.
      const ChewDetection long_burst = detect_raw(det, raw_window(2, fs, burst(fs, 4.0, 0.75, 2.5), rng));
      const ChewDetection short_burst = detect_raw(det, raw_window(2, fs, burst(fs, 4.0, 1.25, 1.5), rng));
      EXPECT_TRUE(long_burst.detected) << fs << " Hz: " << long_burst.active_samples;
      EXPECT_FALSE(short_burst.detected) << fs << " Hz: " << short_burst.active_samples;
    }
  }
}

TEST(ChewDetector, RhythmicChewingIsDetectedAndRestIsNot) {
  const ChewDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(41);
  for (int trial = 0; trial < 5; ++trial) {
    const ChewDetection chewing = detect_raw(det, raw_window(2, 512.0, rhythmic_chewing(512.0, 4.0, 0.0, 4.0), rng));
    EXPECT_TRUE(chewing.detected) << chewing.active_samples;
    EXPECT_GT(chewing.score, 1.0);
    const ChewDetection rest = detect_raw(det, raw_window(2, 512.0, burst(512.0, 4.0, 0.0, 0.0), rng));
    EXPECT_FALSE(rest.detected) << rest.active_samples;
    EXPECT_LT(rest.active_samples, 100);
    EXPECT_EQ(det.decode(det.filter_window(raw_window(2, 512.0, burst(512.0, 4.0, 0.0, 0.0), rng))).label, 0);
  }
}

TEST(ChewDetector, RunsOnT7AloneAsTheRealTimeSystem) {
  const ChewDetector det = calibrated_detector(128.0, {"T7"});
  auto rng = kernel::RandomStream::from_seed(42);
  EXPECT_EQ(det.required_samples(), 256);
  EXPECT_TRUE(detect_raw(det, raw_window(1, 128.0, burst(128.0, 4.0, 0.5, 3.0), rng)).detected);
  EXPECT_FALSE(detect_raw(det, raw_window(1, 128.0, burst(128.0, 4.0, 0.0, 0.0), rng)).detected);
}

TEST(ChewDetector, JsonRoundTripAndBadUse) {
  const ChewDetector det = calibrated_detector(512.0);
  ChewDetector loaded;
  loaded.load_json(nlohmann::json::parse(det.to_json().dump()));
  EXPECT_EQ(loaded.to_json(), det.to_json());
  auto rng = kernel::RandomStream::from_seed(43);
  const Eigen::MatrixXd w = det.filter_window(raw_window(2, 512.0, burst(512.0, 4.0, 0.5, 2.2), rng));
  EXPECT_EQ(loaded.detect(w).active_samples, det.detect(w).active_samples);
  ChewDetector fresh;
  EXPECT_THROW(fresh.detect(w), std::logic_error);
  EXPECT_THROW(fresh.calibrate({{w, 0, 0}}, rng), std::invalid_argument);  // no chewing epoch
  EXPECT_THROW(det.detect(Eigen::MatrixXd::Zero(3, 100)), std::invalid_argument);
  EXPECT_EQ(fresh.preprocess().band.type, dsp::BandType::kHighpass);
  ChewDetectorOptions o;
  o.second_average_s = 0.0;
  EXPECT_THROW(ChewDetector{o}, std::invalid_argument);
  o = {};
  o.channels = {};
  EXPECT_THROW(ChewDetector{o}, std::invalid_argument);
}
