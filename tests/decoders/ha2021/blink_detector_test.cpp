// The triple eye-blink detector (Ha 2021 Section 2.1.4; models/decoders/ha2021/blink_detector.hpp)
// on synthetic FPz: raised-cosine blinks of 120 uV lasting 0.25 s (the simulated profiles'
// defaults) on 10 uV of low-frequency background EEG and 2 uV of sensor noise, band-passed by the
// detector's own filter. Calibrated per "subject" on ten triple-blink epochs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "models/decoders/ha2021/blink_detector.hpp"
#include "tests/decoders/ha2021/ha2021_test_signals.hpp"

using namespace bcisim;
using decoders::Epoch;
using decoders::ha2021::BlinkDetection;
using decoders::ha2021::BlinkDetector;
using decoders::ha2021::BlinkDetectorOptions;
namespace sig = decoders::ha2021::testing;

namespace {

constexpr double kBlinkUv = 120.0;

// A raw FPz window of window_s: background plus `count` blinks spaced by spacing_s from first_s.
Eigen::MatrixXd raw_window(double fs_hz, double window_s, int count, double spacing_s, kernel::RandomStream& rng,
                           double first_s = 0.8, double amplitude_uv = kBlinkUv) {
  const auto n = static_cast<Eigen::Index>(window_s * fs_hz);
  Eigen::VectorXd x = sig::background_uv(n, fs_hz, 10.0, 2.0, rng);
  sig::add_blinks(x, fs_hz, count, first_s, spacing_s, amplitude_uv);
  return x.transpose();
}

BlinkDetector calibrated_detector(double fs_hz, double window_s = 3.0, BlinkDetectorOptions o = {}) {
  o.fs_hz = fs_hz;
  o.window_s = window_s;
  BlinkDetector det(o);
  auto rng = kernel::RandomStream::from_seed(2021);
  std::vector<Epoch> epochs;
  for (int r = 0; r < 10; ++r) {
    const double spacing = 0.4 + 0.03 * r;  // the subject's own pace, inside 0.3-0.8 s
    epochs.push_back({det.filter_window(raw_window(fs_hz, window_s, 3, spacing, rng)), 1, r});
    epochs.push_back({det.filter_window(raw_window(fs_hz, window_s, 0, 0.5, rng)), 0, r});  // ignored
  }
  det.calibrate(epochs, rng);
  return det;
}

BlinkDetection detect_raw(const BlinkDetector& det, const Eigen::MatrixXd& raw) { return det.detect(det.filter_window(raw)); }

}  // namespace

TEST(BlinkDetector, ThresholdIsHalfTheMeanCalibrationBlinkHeight) {
  const BlinkDetector det = calibrated_detector(512.0);
  ASSERT_TRUE(det.calibrated());
  EXPECT_DOUBLE_EQ(det.calibration().threshold_uv, 0.5 * det.calibration().mean_peak_uv);
  EXPECT_DOUBLE_EQ(det.calibration().cwt_threshold, 0.5 * det.calibration().mean_cwt_peak);
  // The 0.5-5 Hz band-pass keeps most of a 0.25 s blink's height.
  EXPECT_GT(det.calibration().mean_peak_uv, 0.6 * kBlinkUv);
  EXPECT_LT(det.calibration().mean_peak_uv, 1.1 * kBlinkUv);
}

TEST(BlinkDetector, ThreeBlinksHalfASecondApartAreDetectedAt512And128Hz) {
  for (const double fs : {512.0, 128.0}) {
    const BlinkDetector det = calibrated_detector(fs);
    auto rng = kernel::RandomStream::from_seed(7);
    for (int trial = 0; trial < 10; ++trial) {
      const BlinkDetection d = detect_raw(det, raw_window(fs, 3.0, 3, 0.5, rng));
      EXPECT_TRUE(d.detected) << fs << " Hz, trial " << trial << ": " << d.peaks_above_threshold << " peaks";
      EXPECT_FALSE(d.from_cwt) << "clean blinks need no fallback";
      ASSERT_EQ(d.peak_times_s.size(), 3u);
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(d.peak_times_s[static_cast<std::size_t>(b)], 0.8 + 0.5 * b, 0.03);
      EXPECT_GE(d.score, 1.0);
      EXPECT_EQ(det.decode(det.filter_window(raw_window(fs, 3.0, 3, 0.5, rng))).label, 1);
    }
  }
}

TEST(BlinkDetector, TwoOrFourBlinksAreNotATripleBlink) {
  const BlinkDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(8);
  for (int trial = 0; trial < 5; ++trial) {
    const BlinkDetection two = detect_raw(det, raw_window(512.0, 3.0, 2, 0.5, rng));
    EXPECT_FALSE(two.detected);
    EXPECT_EQ(two.peaks_above_threshold, 2);
    const BlinkDetection four = detect_raw(det, raw_window(512.0, 3.0, 4, 0.5, rng, 0.5));
    EXPECT_FALSE(four.detected);
    EXPECT_EQ(four.peaks_above_threshold, 4);
    EXPECT_EQ(det.decode(det.filter_window(raw_window(512.0, 3.0, 4, 0.5, rng, 0.5))).label, 0);
  }
}

TEST(BlinkDetector, IntervalsOutsideThreeToEightTenthsOfASecondAreRejected) {
  const BlinkDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(9);
  for (int trial = 0; trial < 5; ++trial) {
    const BlinkDetection slow = detect_raw(det, raw_window(512.0, 3.0, 3, 0.9, rng, 0.4));
    EXPECT_FALSE(slow.detected) << "0.9 s apart";
    EXPECT_EQ(slow.peaks_above_threshold, 3) << "three blinks seen, rejected for their pace";
    // 0.28 s apart: a very fast triple (the "mistake-blink"), still three separate peaks.
    const BlinkDetection fast = detect_raw(det, raw_window(512.0, 3.0, 3, 0.28, rng));
    EXPECT_FALSE(fast.detected) << "0.28 s apart";
    // Just inside the range on both sides: detected.
    EXPECT_TRUE(detect_raw(det, raw_window(512.0, 3.0, 3, 0.75, rng, 0.4)).detected);
    EXPECT_TRUE(detect_raw(det, raw_window(512.0, 3.0, 3, 0.35, rng)).detected);
  }
}

TEST(BlinkDetector, NoBlinksGiveNothingAndScoreZero) {
  const BlinkDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(10);
  for (int trial = 0; trial < 5; ++trial) {
    const BlinkDetection d = detect_raw(det, raw_window(512.0, 3.0, 0, 0.5, rng));
    EXPECT_FALSE(d.detected);
    EXPECT_EQ(d.peaks_above_threshold, 0);
    EXPECT_EQ(d.score, 0.0);
  }
}

// Issue 17: a NaN or an infinity in the window is no triple blink and no NaN score; a blink
// window around it is still detected (decoders::rejected_window()).
TEST(BlinkDetector, ANonFiniteWindowIsRejectedNotDecided) {
  const BlinkDetector det = calibrated_detector(512.0);
  auto rng = kernel::RandomStream::from_seed(12);
  const Eigen::MatrixXd sound = det.filter_window(raw_window(512.0, 3.0, 3, 0.5, rng));
  ASSERT_EQ(det.decode(sound).label, 1);
  ASSERT_FALSE(det.decode(sound).rejected);
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Eigen::MatrixXd w = sound;
    w(0, 700) = bad;
    const decoders::Decision d = det.decode(w);
    EXPECT_TRUE(d.rejected) << bad;
    EXPECT_EQ(d.label, 0) << bad;
    EXPECT_EQ(d.score, 0.0) << bad;
  }
}

// Step (3): two windows where step (1) miscounts and the Mexican-hat CWT, tuned to blink widths,
// finds the three blinks; with the fallback off, both are missed. (Found with
// /usr/bin/python3, scipy and pywt on the noise-free signals first.)
TEST(BlinkDetector, WaveletFallbackRecoversTripleBlinksThatTheBandPassedPeaksMiss) {
  const BlinkDetector det = calibrated_detector(512.0);
  BlinkDetectorOptions no_fallback = det.options();
  no_fallback.cwt_fallback = false;
  BlinkDetector plain(no_fallback);
  plain.set_calibration(det.calibration().mean_peak_uv, det.calibration().mean_cwt_peak);
  auto rng = kernel::RandomStream::from_seed(11);
  for (int trial = 0; trial < 10; ++trial) {
    // (a) A 4.5 Hz oscillation of 45 uV (fluttering lids, inside the 0.5-5 Hz band): its crests
    // pass the band-passed threshold all over the window; at the blink scales the CWT passes 4.5 Hz
    // much less than a blink and finds the three blinks alone.
    Eigen::MatrixXd fluttering = raw_window(512.0, 3.0, 3, 0.5, rng);
    for (Eigen::Index i = 0; i < fluttering.cols(); ++i) {
      const double t_s = static_cast<double>(i) / 512.0;
      fluttering(0, i) += 45.0 * std::sin(2.0 * std::numbers::pi * 4.5 * (t_s - 1.8) + 1.5 * std::numbers::pi);
    }
    const BlinkDetection a = detect_raw(det, fluttering);
    EXPECT_GT(a.peaks_above_threshold, 3) << "trial " << trial;
    EXPECT_TRUE(a.detected && a.from_cwt) << "trial " << trial << ": " << a.cwt_peaks_above_threshold << " CWT peaks";
    EXPECT_FALSE(detect_raw(plain, fluttering).detected);
    // (b) A 0.7 Hz slow wave of 80 uV (an eye movement, inside the 0.5-5 Hz band) adds a crest
    // between the first two blinks and sinks the third below threshold: three peaks, too close.
    Eigen::MatrixXd wavy = raw_window(512.0, 3.0, 3, 0.5, rng);
    for (Eigen::Index i = 0; i < wavy.cols(); ++i) {
      const double t_s = static_cast<double>(i) / 512.0;
      wavy(0, i) += 80.0 * std::sin(2.0 * std::numbers::pi * 0.7 * (t_s - 1.8) + 1.5 * std::numbers::pi);
    }
    const BlinkDetection b = detect_raw(det, wavy);
    EXPECT_TRUE(b.detected && b.from_cwt) << "trial " << trial << ": " << b.peaks_above_threshold << " / "
                                          << b.cwt_peaks_above_threshold << " peaks";
    ASSERT_EQ(b.peak_times_s.size(), 3u);
    EXPECT_NEAR(b.peak_times_s[2], 1.8, 0.03);
    EXPECT_FALSE(detect_raw(plain, wavy).detected);
  }
}

TEST(BlinkDetector, JsonRoundTripKeepsOptionsAndCalibration) {
  BlinkDetectorOptions o;
  o.min_prominence_fraction = 0.1;
  o.cwt_scales_s = {0.08, 0.12};
  const BlinkDetector det = calibrated_detector(512.0, 3.0, o);
  BlinkDetector loaded;
  loaded.load_json(nlohmann::json::parse(det.to_json().dump()));
  EXPECT_EQ(loaded.to_json(), det.to_json());
  EXPECT_EQ(loaded.options().cwt_scales_s, o.cwt_scales_s);
  EXPECT_DOUBLE_EQ(loaded.calibration().threshold_uv, det.calibration().threshold_uv);
  EXPECT_DOUBLE_EQ(loaded.calibration().cwt_threshold, det.calibration().cwt_threshold);
  auto rng = kernel::RandomStream::from_seed(12);
  const Eigen::MatrixXd w = det.filter_window(raw_window(512.0, 3.0, 3, 0.5, rng));
  EXPECT_EQ(loaded.decode(w).label, det.decode(w).label);
  EXPECT_EQ(loaded.decode(w).score, det.decode(w).score);
  // An uncalibrated detector saves no calibration and reloads uncalibrated.
  BlinkDetector fresh;
  fresh.load_json(BlinkDetector().to_json());
  EXPECT_FALSE(fresh.calibrated());
  EXPECT_THROW(fresh.load_json(nlohmann::json{{"name", "other"}}), std::invalid_argument);
}

TEST(BlinkDetector, RejectsBadUseAndBadOptions) {
  BlinkDetector det;
  EXPECT_EQ(det.preprocess().channels, std::vector<std::string>{"FPz"});
  EXPECT_FALSE(det.preprocess().common_average_reference);
  EXPECT_THROW(det.detect(Eigen::MatrixXd::Zero(1, 100)), std::logic_error);  // before calibration
  auto rng = kernel::RandomStream::from_seed(13);
  EXPECT_THROW(det.calibrate({{Eigen::MatrixXd::Zero(1, 100), 0, 0}}, rng), std::invalid_argument);  // no blink epoch
  det.set_calibration(80.0, 500.0);
  EXPECT_THROW(det.detect(Eigen::MatrixXd::Zero(2, 100)), std::invalid_argument);
  EXPECT_NO_THROW(det.detect(Eigen::MatrixXd::Zero(1, 100)));
  BlinkDetectorOptions o;
  o.high_hz = 300.0;  // above Nyquist at 512 Hz
  EXPECT_THROW(BlinkDetector{o}, std::invalid_argument);
  o = {};
  o.min_interval_s = 0.9;
  EXPECT_THROW(BlinkDetector{o}, std::invalid_argument);
  o = {};
  o.cwt_scales_s = {0.0001};  // a single-tap wavelet
  EXPECT_THROW(BlinkDetector{o}, std::invalid_argument);
}
