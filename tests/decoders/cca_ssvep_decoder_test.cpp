// CCA reference SSVEP decoder (Lin 2006; models/decoders/cca_ssvep_decoder.hpp): correlations of
// known sinusoids, invariances, the Nyquist rule, the calibrated 4-class decoder and the
// training-free 3-class argmax on simulated calibration sessions split by repetition, JSON round
// trip and shape checks. The canonical correlations themselves are checked against scipy and
// scikit-learn by tests/oracle/test_cca_oracle.py. DISABLED_SevenInstanceReport prints the same
// 7-instance evaluation as SsvepDecoder.DISABLED_SevenInstanceReport, for comparison; run it with
//   decoders_tests --gtest_also_run_disabled_tests --gtest_filter='CcaSsvep.DISABLED_*'
// and BCISIM_CCA_SUBJECTS / BCISIM_CCA_HARMONICS to vary it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "models/decoders/cca_ssvep_decoder.hpp"
#include "models/decoders/rakshit2020/ssvep_decoder.hpp"
#include "models/ml/classification_metrics.hpp"
#include "tests/decoders/rakshit2020/calibration_fixture.hpp"

using namespace bcisim;
using decoders::CcaSsvepDecoder;
using decoders::CcaSsvepDecoderOptions;
using decoders::Epoch;

namespace {

constexpr double kFs = 200.0;
constexpr int kSamples = 200;  // 1 s

// Two channels: white noise of sd noise_uv plus a sinusoid at f_hz (channel-dependent amplitude
// and phase; none if f_hz == 0).
Eigen::MatrixXd sinusoid_window(double f_hz, double amplitude_uv, double noise_uv, kernel::RandomStream& rng) {
  Eigen::MatrixXd w(2, kSamples);
  for (int c = 0; c < 2; ++c) {
    for (int i = 0; i < kSamples; ++i) {
      const double arg = 2.0 * std::numbers::pi * f_hz * i / kFs + 0.7 * c;
      const double s = f_hz > 0.0 ? amplitude_uv * (1.0 + 0.5 * c) * std::sin(arg) : 0.0;
      w(c, i) = s + rng.normal(0.0, noise_uv);
    }
  }
  return w;
}

// Synthetic labelled epochs 0..3 (0: noise only; k: the k-th LED with harmonics 1/h).
std::vector<Epoch> synthetic_epochs(int per_label, double amplitude_uv, std::uint64_t seed) {
  constexpr std::array<double, 3> kLed{7.0, 10.0, 12.0};
  kernel::RandomStream rng = kernel::RandomStream::from_seed(seed);
  std::vector<Epoch> out;
  for (int r = 0; r < per_label; ++r) {
    for (int label = 0; label <= 3; ++label) {
      Eigen::MatrixXd w = sinusoid_window(0.0, 0.0, 5.0, rng);
      if (label > 0) {
        const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
        for (int h = 1; h <= 3; ++h) {
          for (int i = 0; i < kSamples; ++i) {
            const double f = kLed[static_cast<std::size_t>(label - 1)];
            const double v = amplitude_uv / h * std::sin(2.0 * std::numbers::pi * h * f * i / kFs + phase);
            w(0, i) += v;
            w(1, i) += 0.8 * v;
          }
        }
      }
      out.push_back({w, label, r});
    }
  }
  return out;
}

struct Score {
  double ca = 0.0;
  double kappa = 0.0;
};

Score evaluate(const CcaSsvepDecoder& dec, const std::vector<Epoch>& test) {
  ml::Labels truth, pred;
  for (const Epoch& e : test) {
    truth.push_back(e.label);
    pred.push_back(dec.decode(e.data).label);
  }
  return {ml::accuracy_percent(truth, pred), ml::cohen_kappa(truth, pred)};
}

// Training-free 3-class CCA on the gaze windows only (labels 1..3), percent correct.
double argmax_accuracy(const CcaSsvepDecoder& dec, const std::vector<Epoch>& epochs) {
  int n = 0, correct = 0;
  for (const Epoch& e : epochs) {
    if (e.label == 0) continue;
    ++n;
    if (dec.argmax_frequency(e.data) == e.label) ++correct;
  }
  return 100.0 * correct / n;
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

}  // namespace

TEST(CcaSsvep, SinusoidAt10HzGivesRhoNearOne) {
  const CcaSsvepDecoder dec;
  ASSERT_EQ(dec.window_samples(), kSamples);  // usable before calibration
  kernel::RandomStream rng = kernel::RandomStream::from_seed(10);
  const Eigen::MatrixXd w = sinusoid_window(10.0, 10.0, 0.5, rng);
  const Eigen::VectorXd rho = dec.correlations(w);
  ASSERT_EQ(rho.size(), 3);
  EXPECT_GT(rho(1), 0.995);  // SNR 10 uV against 0.5 uV of noise
  EXPECT_LT(rho(0), 0.4);
  EXPECT_LT(rho(2), 0.4);
  EXPECT_EQ(dec.argmax_frequency(w), 2);
  // The one-QR path equals the general canonical_correlation on each reference.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(rho(k), decoders::canonical_correlation(w, dec.references().signals(k)), 1e-12) << k;
  }
  // A single channel that IS a phase-shifted reference sinusoid: rho = 1 up to rounding.
  Eigen::MatrixXd pure(1, kSamples);
  for (int i = 0; i < kSamples; ++i) pure(0, i) = 3.0 * std::sin(2.0 * std::numbers::pi * 10.0 * i / kFs + 1.1) + 2.0;
  EXPECT_NEAR(decoders::cca_correlations(pure, dec.references())(1), 1.0, 1e-12);
}

TEST(CcaSsvep, RhoIsInvariantToChannelScaleAndOffset) {
  const CcaSsvepDecoder dec;
  kernel::RandomStream rng = kernel::RandomStream::from_seed(11);
  const Eigen::MatrixXd w = sinusoid_window(12.0, 2.0, 3.0, rng);
  Eigen::MatrixXd v = w;
  v.row(0) = 1e3 * w.row(0).array() + 50.0;
  v.row(1) = -1e-2 * w.row(1).array() - 20.0;  // a sign flip as well
  const Eigen::VectorXd a = dec.correlations(w), b = dec.correlations(v);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a(k), b(k), 1e-12) << k;
  EXPECT_GT(a(2), 0.5);
  // No variance at all: nothing correlates.
  const Eigen::VectorXd z = dec.correlations(Eigen::MatrixXd::Constant(2, kSamples, 7.0));
  EXPECT_EQ(z, Eigen::VectorXd::Zero(3));
  // A duplicated channel adds no direction: rho of [x; 2x] equals rho of x.
  Eigen::MatrixXd dup(2, kSamples);
  dup.row(0) = w.row(0);
  dup.row(1) = 2.0 * w.row(0);
  const Eigen::VectorXd d = dec.correlations(dup);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d(k), decoders::canonical_correlation(w.row(0), dec.references().signals(k)), 1e-12);
}

TEST(CcaSsvep, HarmonicsAtOrAboveNyquistAreSkipped) {
  // fs 200 Hz: 40 Hz keeps 40 and 80 Hz (120 Hz skipped), 50 Hz keeps only 50 (100 Hz = Nyquist).
  const decoders::CcaReferences r({7.0, 40.0, 50.0}, 3, kFs, kSamples);
  EXPECT_EQ(r.harmonics_kept(0), 3);
  EXPECT_EQ(r.harmonics_kept(1), 2);
  EXPECT_EQ(r.harmonics_kept(2), 1);
  EXPECT_EQ(r.signals(2).rows(), 2);
  EXPECT_EQ(r.basis(0).cols(), 6);
  // An orthonormal basis.
  EXPECT_LT((r.basis(0).transpose() * r.basis(0) - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(decoders::CcaReferences({7.0, 100.0}, 3, kFs, kSamples), std::invalid_argument);
  EXPECT_THROW(decoders::CcaReferences({}, 3, kFs, kSamples), std::invalid_argument);
  EXPECT_THROW(decoders::CcaReferences({7.0}, 0, kFs, kSamples), std::invalid_argument);
}

TEST(CcaSsvep, DefaultsMatchThePapersSsvepDecoder) {
  const CcaSsvepDecoder dec;
  const decoders::SsvepDecoder paper;
  EXPECT_EQ(dec.name(), "cca_ssvep");
  EXPECT_EQ(dec.labels(), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(dec.window_s(), paper.window_s());
  EXPECT_DOUBLE_EQ(dec.processing_time_s(), paper.processing_time_s());
  EXPECT_EQ(dec.options().stimulus_hz, paper.options().features.stimulus_hz);
  const decoders::PreprocessSpec& a = dec.preprocess();
  const decoders::PreprocessSpec& b = paper.preprocess();
  EXPECT_EQ(a.common_average_reference, b.common_average_reference);
  EXPECT_EQ(a.band.type, b.band.type);
  EXPECT_EQ(a.band.f1_hz, b.band.f1_hz);
  EXPECT_EQ(a.band.f2_hz, b.band.f2_hz);
  EXPECT_EQ(a.order_n, b.order_n);
  EXPECT_EQ(a.passband_ripple_db, b.passband_ripple_db);
  EXPECT_EQ(a.stopband_attenuation_db, b.stopband_attenuation_db);
  EXPECT_EQ(a.channels, b.channels);
}

TEST(CcaSsvep, LdaLearnsTheRestClassOnSyntheticSsvep) {
  CcaSsvepDecoder dec;
  kernel::RandomStream rng = kernel::RandomStream::from_seed(1);
  dec.calibrate(synthetic_epochs(40, 3.0, 1), rng);
  ASSERT_TRUE(dec.calibrated());
  const std::vector<Epoch> test = synthetic_epochs(25, 3.0, 2);
  EXPECT_GT(evaluate(dec, test).ca, 95.0);
  for (const Epoch& e : test) EXPECT_GE(dec.decode(e.data).score, 0.0);  // a margin
}

TEST(CcaSsvep, SimulatedSessionsClearlyAboveChance) {
  // Train on repetitions 0-41, test on 42-59. Per repetition there are 7 no-SSVEP windows and 3
  // per LED: always answering "nothing" scores 7/16 = 43.75 % (kappa 0). The training-free
  // argmax is scored on the gaze windows alone (3 classes, chance 33.3 %).
  // Measured: subject 0 CA 65.6 %, kappa 0.48, argmax 68.5 %; subject 2 CA 77.4 %, kappa 0.67,
  // argmax 88.3 % (the paper's decoder on the same split: 70.1 % / 0.57 and 68.1 % / 0.55). The
  // bounds leave about 10 points of slack below the weaker subject.
  for (std::uint64_t subject : {0u, 2u}) {
    const auto epochs =
        decoders::testing::calibration_epochs_for(CcaSsvepDecoder{}.preprocess(), run::EpochFamily::kSsvep, subject);
    std::vector<Epoch> train, test;
    for (const Epoch& e : epochs) (e.group < 42 ? train : test).push_back(e);
    CcaSsvepDecoder dec;
    kernel::RandomStream rng = kernel::RandomStream::from_seed(100 + subject);
    dec.calibrate(train, rng);
    const Score s = evaluate(dec, test);
    const double argmax = argmax_accuracy(dec, test);
    std::printf("subject %d: CA %.1f %%, kappa %.2f; argmax (3 classes) %.1f %% (%zu test windows)\n", static_cast<int>(subject),
                s.ca, s.kappa, argmax, test.size());
    EXPECT_GT(s.ca, 55.0) << "subject " << subject;
    EXPECT_GT(s.kappa, 0.35) << "subject " << subject;
    EXPECT_GT(argmax, 55.0) << "subject " << subject;
  }
}

TEST(CcaSsvep, JsonRoundTripDecidesBitForBit) {
  const std::vector<Epoch> train = synthetic_epochs(20, 1.0, 5);
  const std::vector<Epoch> test = synthetic_epochs(10, 1.0, 6);
  CcaSsvepDecoderOptions opt;
  opt.harmonics = 4;
  CcaSsvepDecoder a(opt), b(opt);
  kernel::RandomStream ra = kernel::RandomStream::from_seed(9), rb = kernel::RandomStream::from_seed(9);
  a.calibrate(train, ra);
  b.calibrate(train, rb);
  const nlohmann::json j = a.to_json();
  EXPECT_EQ(j.dump(), b.to_json().dump());  // deterministic calibration
  CcaSsvepDecoder c;
  c.load_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(c.options().harmonics, 4);
  EXPECT_EQ(c.to_json().dump(), j.dump());
  for (const Epoch& e : test) {
    const auto da = a.decode(e.data), dc = c.decode(e.data);
    EXPECT_EQ(da.label, dc.label);
    EXPECT_EQ(da.score, dc.score);  // bit-identical
    EXPECT_EQ(a.correlations(e.data), c.correlations(e.data));
  }
  // An uncalibrated decoder round-trips as uncalibrated; another decoder's JSON is refused.
  CcaSsvepDecoder d;
  d.load_json(CcaSsvepDecoder{}.to_json());
  EXPECT_FALSE(d.calibrated());
  EXPECT_THROW(d.load_json(decoders::SsvepDecoder{}.to_json()), std::invalid_argument);
}

// FBCCA (Chen et al. 2015): the filter bank learns the rest class on synthetic SSVEPs like plain
// CCA, round-trips through JSON with its sub-bands, and refuses a sub-band outside (0, fs / 2).
// Its sections and rho~ are compared with scipy by tests/oracle/test_cca_oracle.py.
TEST(CcaSsvep, FilterBankCcaDecidesAndRoundTrips) {
  // A clear SSVEP (3 uV in 5 uV of white noise). On these synthetic windows (three harmonics,
  // white noise up to 100 Hz, two channels) FBCCA's higher sub-bands and extra harmonics hold
  // only noise, so at weaker amplitudes it trails plain CCA (printed): its gain needs harmonics
  // that real SSVEPs have and these windows do not.
  const std::vector<Epoch> train = synthetic_epochs(20, 3.0, 5);
  const std::vector<Epoch> test = synthetic_epochs(10, 3.0, 6);
  CcaSsvepDecoder fb(decoders::fbcca_options({}));
  ASSERT_TRUE(fb.filter_bank());
  EXPECT_EQ(fb.sub_bands().size(), 5u);
  EXPECT_EQ(fb.preprocess().band.f2_hz, 90.0);
  kernel::RandomStream rng = kernel::RandomStream::from_seed(9);
  fb.calibrate(train, rng);
  CcaSsvepDecoder plain;
  plain.calibrate(train, rng);
  std::printf("argmax: CCA %.1f %%, FBCCA %.1f %%; with rest: CCA %.1f %%, FBCCA %.1f %%\n", argmax_accuracy(plain, test), argmax_accuracy(fb, test),
              evaluate(plain, test).ca, evaluate(fb, test).ca);
  int correct = 0;
  for (const Epoch& e : test) correct += fb.decode(e.data).label == e.label;
  EXPECT_GT(correct, static_cast<int>(0.9 * static_cast<double>(test.size())));
  CcaSsvepDecoder loaded;
  loaded.load_json(nlohmann::json::parse(fb.to_json().dump()));
  EXPECT_TRUE(loaded.filter_bank());
  EXPECT_EQ(loaded.to_json().dump(), fb.to_json().dump());
  for (const Epoch& e : test) EXPECT_EQ(loaded.correlations(e.data), fb.correlations(e.data));
  // Plain CCA writes no filter bank (its saved models are as before).
  EXPECT_FALSE(CcaSsvepDecoder{}.to_json()["options"].contains("sub_band_low_hz"));
  CcaSsvepDecoderOptions bad = decoders::fbcca_options({});
  bad.sub_band_high_hz = 120.0;
  EXPECT_THROW(CcaSsvepDecoder{bad}, std::invalid_argument);
  bad = decoders::fbcca_options({});
  bad.sub_band_low_hz.push_back(0.0);
  EXPECT_THROW(CcaSsvepDecoder{bad}, std::invalid_argument);
}

TEST(CcaSsvep, CalibrationAdoptsTheEpochLength) {
  // The online loop may calibrate on windows of online.window: 0.5 s epochs give 100-sample
  // references, and decode() then wants 100 samples.
  std::vector<Epoch> train = synthetic_epochs(20, 3.0, 7);
  for (Epoch& e : train) e.data = e.data.leftCols(100).eval();
  CcaSsvepDecoder dec;
  kernel::RandomStream rng = kernel::RandomStream::from_seed(1);
  dec.calibrate(train, rng);
  EXPECT_EQ(dec.window_samples(), 100);
  EXPECT_NO_THROW(dec.decode(train.front().data));
  EXPECT_THROW(dec.decode(Eigen::MatrixXd::Zero(2, kSamples)), std::invalid_argument);
  CcaSsvepDecoder back;
  back.load_json(dec.to_json());
  EXPECT_EQ(back.window_samples(), 100);
}

TEST(CcaSsvep, WrongShapesAndLabelsThrow) {
  CcaSsvepDecoder dec;
  EXPECT_THROW(dec.decode(Eigen::MatrixXd::Zero(2, kSamples)), std::logic_error);  // not calibrated
  EXPECT_THROW(dec.correlations(Eigen::MatrixXd::Zero(3, kSamples)), std::invalid_argument);
  EXPECT_THROW(dec.correlations(Eigen::MatrixXd::Zero(2, kSamples + 1)), std::invalid_argument);
  kernel::RandomStream rng = kernel::RandomStream::from_seed(1);
  std::vector<Epoch> train = synthetic_epochs(10, 3.0, 3);
  dec.calibrate(train, rng);
  EXPECT_THROW(dec.decode(Eigen::MatrixXd::Zero(2, kSamples - 1)), std::invalid_argument);
  EXPECT_THROW(dec.decode(Eigen::MatrixXd::Zero(1, kSamples)), std::invalid_argument);
  // A label out of range, a missing class, mixed shapes.
  std::vector<Epoch> bad = train;
  bad.front().label = 4;
  EXPECT_THROW(dec.calibrate(bad, rng), std::invalid_argument);
  std::vector<Epoch> no_rest;
  for (const Epoch& e : train) {
    if (e.label != 0) no_rest.push_back(e);
  }
  EXPECT_THROW(dec.calibrate(no_rest, rng), std::invalid_argument);
  bad = train;
  bad.back().data = Eigen::MatrixXd::Zero(2, kSamples - 1);
  EXPECT_THROW(dec.calibrate(bad, rng), std::invalid_argument);
  EXPECT_TRUE(dec.calibrated());  // a failed calibration keeps the previous model
  CcaSsvepDecoderOptions o;
  o.channels.clear();
  EXPECT_THROW(CcaSsvepDecoder{o}, std::invalid_argument);
  o = {};
  o.stimulus_hz = {7.0, 120.0};
  EXPECT_THROW(CcaSsvepDecoder{o}, std::invalid_argument);
}

TEST(CcaSsvep, DISABLED_SevenInstanceReport) {
  // Section V.E protocol as the paper's decoder's report: the 60 repetitions cut into 7
  // contiguous blocks (block = group * 7 / 60), each block the test set once.
  const int subjects = env_int("BCISIM_CCA_SUBJECTS", 10);
  CcaSsvepDecoderOptions opt;
  opt.harmonics = env_int("BCISIM_CCA_HARMONICS", opt.harmonics);
  std::printf("CCA, Nh %d, LDA (Ledoit-Wolf) on rho_1..rho_%zu\n", opt.harmonics, opt.stimulus_hz.size());
  double sum_ca = 0.0, sum_kappa = 0.0, sum_argmax = 0.0;
  for (int subject = 0; subject < subjects; ++subject) {
    const auto epochs = decoders::testing::calibration_epochs_for(CcaSsvepDecoder{opt}.preprocess(), run::EpochFamily::kSsvep,
                                                                  static_cast<std::uint64_t>(subject));
    double ca = 0.0, kappa = 0.0, argmax = 0.0;
    for (int fold = 0; fold < 7; ++fold) {
      std::vector<Epoch> train, test;
      for (const Epoch& e : epochs) (e.group * 7 / 60 == fold ? test : train).push_back(e);
      CcaSsvepDecoder dec(opt);
      kernel::RandomStream rng = kernel::RandomStream::from_seed(1);
      dec.calibrate(train, rng);
      const Score s = evaluate(dec, test);
      ca += s.ca / 7.0;
      kappa += s.kappa / 7.0;
      argmax += argmax_accuracy(dec, test) / 7.0;
    }
    std::printf("subject %2d: CA %5.1f %%  kappa %.2f  argmax (3 classes) %5.1f %%\n", subject + 1, ca, kappa, argmax);
    sum_ca += ca;
    sum_kappa += kappa;
    sum_argmax += argmax;
  }
  std::printf("mean      : CA %5.1f %%  kappa %.2f  argmax (3 classes) %5.1f %%\n", sum_ca / subjects, sum_kappa / subjects,
              sum_argmax / subjects);
}
