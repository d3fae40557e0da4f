// The SSVEP detector (Ha 2021 Section 2.1.4; models/decoders/ha2021/ssvep_detector.hpp): EMSI,
// with MSI and CCA beside it, on synthetic O1/Oz/O2/Cz windows; the S-estimator and MSI on
// hand-computable cases; the delay embedding; the Cz re-reference; JSON. The indices themselves
// are checked against an independent numpy MSI/EMSI by tests/oracle/test_ha2021_detectors_oracle.py.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "models/decoders/cca_ssvep_decoder.hpp"
#include "models/decoders/ha2021/ssvep_detector.hpp"
#include "models/decoders/ha2021/synchronization_index.hpp"
#include "tests/decoders/ha2021/ha2021_test_signals.hpp"

using namespace bcisim;
using decoders::ha2021::MsiReferences;
using decoders::ha2021::SsvepDetection;
using decoders::ha2021::SsvepDetector;
using decoders::ha2021::SsvepDetectorOptions;
using decoders::ha2021::SsvepMethod;
namespace sig = decoders::ha2021::testing;

namespace {

const std::vector<double> kLeds{7.4, 8.43, 9.8, 11.7, 13.7};

// A raw window of the detector's rows (its channels, then Cz): at every occipital channel an SSVEP
// at f_hz (harmonics h = 1..3 of amplitude ssvep_uv / h, a phase and gain per channel), plus
// background of its own; every row, Cz included, also carries a common background (what the Cz
// reference removes). f_hz = 0: no SSVEP.
Eigen::MatrixXd raw_window(int channels, double fs_hz, double window_s, double f_hz, double ssvep_uv, kernel::RandomStream& rng) {
  const auto n = static_cast<Eigen::Index>(std::lround(window_s * fs_hz));
  const Eigen::VectorXd common = sig::background_uv(n, fs_hz, 8.0, 1.0, rng);
  Eigen::MatrixXd w(channels + 1, n);
  for (int c = 0; c <= channels; ++c) w.row(c) = (common + sig::background_uv(n, fs_hz, 6.0, 3.0, rng)).transpose();
  if (f_hz > 0.0) {
    for (int c = 0; c < channels; ++c) {
      const double gain = 1.0 - 0.15 * c;
      for (int h = 1; h <= 3; ++h) {
        const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
        for (Eigen::Index i = 0; i < n; ++i) {
          w(c, i) += gain * ssvep_uv / h * std::sin(2.0 * std::numbers::pi * h * f_hz * static_cast<double>(i) / fs_hz + phase);
        }
      }
    }
  }
  return w;
}

SsvepDetector detector(double fs_hz, std::vector<std::string> channels = {"O1", "Oz", "O2"}) {
  SsvepDetectorOptions o;
  o.fs_hz = fs_hz;
  o.channels = std::move(channels);
  return SsvepDetector(o);
}

}  // namespace

TEST(SynchronizationIndex, SEstimatorOnHandComputedEigenvalues) {
  // R = I (no synchronisation): lambda' = 1/P each, sum lambda' ln lambda' = -ln P: S = 0.
  EXPECT_NEAR(decoders::ha2021::s_estimator(Eigen::VectorXd::Ones(6)), 0.0, 1e-15);
  // All weight on one eigenvalue: S = 1 + 1 ln 1 / ln 2 = 1.
  EXPECT_DOUBLE_EQ(decoders::ha2021::s_estimator((Eigen::VectorXd(2) << 2.0, 0.0).finished()), 1.0);
  // (1.5, 0.5): lambda' = (3/4, 1/4), S = 1 + (3/4 ln 3/4 + 1/4 ln 1/4) / ln 2
  //   = 1 + 3/4 log2 3 - 3/2 - 1/2 = 3/4 log2 3 - 1 = 0.188722.
  EXPECT_NEAR(decoders::ha2021::s_estimator((Eigen::VectorXd(2) << 1.5, 0.5).finished()), 0.75 * std::log2(3.0) - 1.0, 1e-15);
  EXPECT_THROW(decoders::ha2021::s_estimator(Eigen::VectorXd::Ones(1)), std::invalid_argument);
}

TEST(SynchronizationIndex, SingleChannelMsiIsTheSEstimatorOfOnePlusMinusTheCanonicalCorrelation) {
  // With one channel R = [[1, k^T], [k, I]] has eigenvalues 1 + rho, 1 - rho and 1 (2 Nh - 1
  // times), rho the canonical correlation: checked against the CCA decoder's own routine.
  auto rng = kernel::RandomStream::from_seed(3);
  const MsiReferences refs({9.8}, 3, 512.0, 1024);
  const decoders::CcaReferences cca({9.8}, 3, 512.0, 1024);
  for (const double amplitude : {0.0, 0.5, 3.0}) {
    const Eigen::MatrixXd x = raw_window(1, 512.0, 2.0, 9.8, amplitude, rng).topRows(1);
    const double rho = decoders::canonical_correlation(x, cca.signals(0));
    Eigen::VectorXd lambda = Eigen::VectorXd::Ones(7);
    lambda(0) = 1.0 + rho;
    lambda(1) = 1.0 - rho;
    EXPECT_NEAR(decoders::ha2021::msi_indices(x, refs)(0), decoders::ha2021::s_estimator(lambda), 1e-12) << amplitude;
  }
}

TEST(SynchronizationIndex, DelayEmbeddingStacksDelayedCopiesAndCutsTheWrappedSamples) {
  Eigen::MatrixXd x(2, 6);
  x << 0, 1, 2, 3, 4, 5, 10, 11, 12, 13, 14, 15;
  const Eigen::MatrixXd e = decoders::ha2021::delay_embed(x, 2, 1);
  // Rows: x(k + 2) (both channels), then x(k); k = 0..3.
  Eigen::MatrixXd expected(4, 4);
  expected << 2, 3, 4, 5, 12, 13, 14, 15, 0, 1, 2, 3, 10, 11, 12, 13;
  EXPECT_EQ(e, expected);
  const Eigen::MatrixXd two = decoders::ha2021::delay_embed(x, 1, 2);  // x(k + 2), x(k + 1), x(k)
  ASSERT_EQ(two.rows(), 6);
  ASSERT_EQ(two.cols(), 4);
  EXPECT_EQ(two(0, 0), 2.0);
  EXPECT_EQ(two(2, 0), 1.0);
  EXPECT_EQ(two(4, 0), 0.0);
  EXPECT_EQ(decoders::ha2021::delay_embed(x, 1, 0), x);
  EXPECT_THROW(decoders::ha2021::delay_embed(x, 0, 1), std::invalid_argument);
  EXPECT_THROW(decoders::ha2021::delay_embed(x, 3, 2), std::invalid_argument);  // nothing left
}

TEST(SsvepDetector, EveryMethodPicksEachLedFromThreeChannelsAt512And128Hz) {
  for (const double fs : {512.0, 128.0}) {
    const SsvepDetector det = detector(fs);
    auto rng = kernel::RandomStream::from_seed(static_cast<std::uint64_t>(fs));
    for (std::size_t k = 0; k < kLeds.size(); ++k) {
      for (int trial = 0; trial < 3; ++trial) {
        const Eigen::MatrixXd w = det.filter_window(raw_window(3, fs, 4.0, kLeds[k], 2.5, rng));
        for (const SsvepMethod m : {SsvepMethod::kEmsi, SsvepMethod::kMsi, SsvepMethod::kCca}) {
          Eigen::Index best = 0;
          det.method_scores(w, m).maxCoeff(&best);
          EXPECT_EQ(best, static_cast<Eigen::Index>(k))
              << decoders::ha2021::ssvep_method_name(m) << " at " << fs << " Hz, LED " << kLeds[k] << " Hz";
        }
        const SsvepDetection d = det.detect(w);  // EMSI by default
        EXPECT_EQ(d.target, static_cast<int>(k) + 1);
        EXPECT_DOUBLE_EQ(d.frequency_hz, kLeds[k]);
        EXPECT_GT(d.margin, 0.0);
        EXPECT_EQ(det.decode(w).label, d.target);
      }
    }
  }
}

// Issue 17: a NaN or an infinity in the window selects no LED and gives no NaN margin; the
// SSVEP window around it is still decided (decoders::rejected_window()).
TEST(SsvepDetector, ANonFiniteWindowIsRejectedNotDecided) {
  const SsvepDetector det = detector(128.0);
  auto rng = kernel::RandomStream::from_seed(17);
  const Eigen::MatrixXd sound = det.filter_window(raw_window(3, 128.0, 4.0, kLeds[2], 2.5, rng));
  ASSERT_EQ(det.decode(sound).label, 3);
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    Eigen::MatrixXd w = sound;
    w(w.rows() - 1, 200) = bad;
    const decoders::Decision d = det.decode(w);
    EXPECT_TRUE(d.rejected) << bad;
    EXPECT_EQ(d.label, 0) << bad;
    EXPECT_EQ(d.score, 0.0) << bad;
  }
}

TEST(SsvepDetector, OneChannelOzWorksAsWell) {
  const SsvepDetector det = detector(512.0, {"Oz"});
  EXPECT_EQ(det.input_rows(), 2);
  EXPECT_EQ(det.preprocess().channels, (std::vector<std::string>{"Oz", "Cz"}));
  auto rng = kernel::RandomStream::from_seed(21);
  for (std::size_t k = 0; k < kLeds.size(); ++k) {
    const Eigen::MatrixXd w = det.filter_window(raw_window(1, 512.0, 4.0, kLeds[k], 2.5, rng));
    const decoders::ha2021::SsvepScores s = det.scores(w);
    Eigen::Index emsi = 0, msi = 0, cca = 0;
    s.emsi.maxCoeff(&emsi);
    s.msi.maxCoeff(&msi);
    s.cca.maxCoeff(&cca);
    EXPECT_EQ(emsi, static_cast<Eigen::Index>(k));
    EXPECT_EQ(msi, static_cast<Eigen::Index>(k));
    EXPECT_EQ(cca, static_cast<Eigen::Index>(k));
  }
}

TEST(SsvepDetector, AnyNumberOfTargetsAndHarmonicsAboveNyquistDropped) {
  SsvepDetectorOptions o;
  o.stimulus_hz = {6.0, 15.0};
  o.fs_hz = 128.0;  // Nh = 5 at 15 Hz reaches 75 Hz: harmonics 5 (75 Hz) is dropped
  const SsvepDetector det(o);
  auto rng = kernel::RandomStream::from_seed(22);
  EXPECT_EQ(det.detect(det.filter_window(raw_window(3, 128.0, 4.0, 15.0, 1.5, rng))).target, 2);
  EXPECT_EQ(det.detect(det.filter_window(raw_window(3, 128.0, 4.0, 6.0, 1.5, rng))).target, 1);
  EXPECT_EQ(det.labels(), (std::vector<int>{0, 1, 2}));
}

TEST(SsvepDetector, WhatCzSharesWithTheOccipitalChannelsIsRemoved) {
  // A 11.7 Hz signal common to every electrode, Cz included (a flicker picked up by the
  // reference), on a window with a 9.8 Hz SSVEP: the Cz re-reference removes it exactly.
  const SsvepDetector det = detector(512.0);
  auto rng = kernel::RandomStream::from_seed(23);
  const Eigen::MatrixXd w = det.filter_window(raw_window(3, 512.0, 4.0, 9.8, 2.5, rng));
  Eigen::MatrixXd shared = w;
  for (Eigen::Index i = 0; i < w.cols(); ++i) {
    shared.col(i).array() += 20.0 * std::sin(2.0 * std::numbers::pi * 11.7 * static_cast<double>(i) / 512.0);
  }
  for (const SsvepMethod m : {SsvepMethod::kEmsi, SsvepMethod::kMsi, SsvepMethod::kCca}) {
    EXPECT_LT((det.method_scores(shared, m) - det.method_scores(w, m)).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_EQ(det.detect(shared).target, 3);
  // Without the reference channel the shared signal wins.
  SsvepDetectorOptions o;
  o.reference_channel = "";
  const SsvepDetector plain(o);
  EXPECT_EQ(plain.input_rows(), 3);
  EXPECT_EQ(plain.detect(w.topRows(3)).target, 3);
  EXPECT_EQ(plain.detect(shared.topRows(3)).target, 4);
}

TEST(SsvepDetector, CalibrationAdoptsTheEpochLengthAndJsonRoundTrips) {
  SsvepDetector det = detector(512.0);
  EXPECT_EQ(det.window_samples(), 2048);
  auto rng = kernel::RandomStream::from_seed(24);
  std::vector<decoders::Epoch> epochs;
  for (int k = 0; k < 5; ++k) epochs.push_back({det.filter_window(raw_window(3, 512.0, 3.0, kLeds[k], 1.5, rng)), k + 1, 0});
  det.calibrate(epochs, rng);
  EXPECT_EQ(det.window_samples(), 1536);  // Table 1's 3 s condition
  EXPECT_EQ(det.detect(epochs[2].data).target, 3);
  SsvepDetector loaded;
  loaded.load_json(nlohmann::json::parse(det.to_json().dump()));
  EXPECT_EQ(loaded.window_samples(), 1536);
  EXPECT_EQ(loaded.to_json(), det.to_json());
  EXPECT_EQ(loaded.detect(epochs[2].data).scores, det.detect(epochs[2].data).scores);
  EXPECT_THROW(det.detect(Eigen::MatrixXd::Zero(4, 2048)), std::invalid_argument);
  EXPECT_THROW(det.detect(Eigen::MatrixXd::Zero(3, 1536)), std::invalid_argument);
  EXPECT_THROW(loaded.load_json(nlohmann::json{{"name", "other"}}), std::invalid_argument);
}

TEST(SsvepDetector, RejectsBadOptions) {
  SsvepDetectorOptions o;
  o.channels = {"Oz", "Cz"};  // the reference among the channels
  EXPECT_THROW(SsvepDetector{o}, std::invalid_argument);
  o = {};
  o.fs_hz = 100.0;  // the 54 Hz edge above Nyquist
  EXPECT_THROW(SsvepDetector{o}, std::invalid_argument);
  o = {};
  o.delay_samples = 0;
  EXPECT_THROW(SsvepDetector{o}, std::invalid_argument);
  o = {};
  o.stimulus_hz = {};
  EXPECT_THROW(SsvepDetector{o}, std::invalid_argument);
  EXPECT_THROW(decoders::ha2021::ssvep_method_from("fbcca"), std::invalid_argument);
  EXPECT_EQ(decoders::ha2021::ssvep_method_from("msi"), SsvepMethod::kMsi);
}
