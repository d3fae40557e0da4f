// MI decoder (models/decoders/rakshit2020/mi_decoder.hpp): pipeline on controlled synthetic ERD, JSON round
// trip, and accuracy on simulated calibration sessions. A disabled test prints the 7-instance
// evaluation of Table IV / Table V (run with --gtest_also_run_disabled_tests
// --gtest_filter='*SevenInstance*').
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "engine/kernel/random.hpp"
#include "models/decoders/rakshit2020/mi_decoder.hpp"
#include "models/ml/classification_metrics.hpp"
#include "tests/decoders/rakshit2020/calibration_fixture.hpp"

using namespace bcisim;
using decoders::Epoch;
using decoders::MiDecoder;
using decoders::MiDecoderOptions;
using decoders::MiVariant;

namespace {

// 6 channels (C3, C4, Cz, P3, P4, Pz) x 200 samples (1 s at 200 Hz): a 12 Hz mu rhythm with
// random phase on C3 and C4 plus noise; left-hand MI (1) desynchronises C4 (right hemisphere),
// right-hand MI (2) C3; no MI (0) keeps both.
Epoch synthetic_epoch(int label, int group, kernel::RandomStream& rng) {
  Epoch e;
  e.label = label;
  e.group = group;
  e.data.resize(6, 200);
  const double amp_c3 = label == 2 ? 0.3 : 1.0, amp_c4 = label == 1 ? 0.3 : 1.0;
  const double p3 = rng.uniform(0.0, 2.0 * M_PI), p4 = rng.uniform(0.0, 2.0 * M_PI);
  for (int t = 0; t < 200; ++t) {
    const double arg = 2.0 * M_PI * 12.0 * t / 200.0;
    for (int c = 0; c < 6; ++c) e.data(c, t) = 0.3 * rng.normal();
    e.data(0, t) += 3.0 * amp_c3 * std::sin(arg + p3);
    e.data(1, t) += 3.0 * amp_c4 * std::sin(arg + p4);
  }
  return e;
}

std::vector<Epoch> synthetic_set(int per_class, kernel::RandomStream& rng) {
  std::vector<Epoch> out;
  for (int i = 0; i < per_class; ++i)
    for (int label = 0; label < 3; ++label) out.push_back(synthetic_epoch(label, i, rng));
  return out;
}

double accuracy(const MiDecoder& dec, const std::vector<Epoch>& test) {
  ml::Labels truth, pred;
  for (const auto& e : test) {
    truth.push_back(e.label);
    pred.push_back(dec.decode(e.data).label);
  }
  return ml::accuracy_percent(truth, pred);
}

MiDecoderOptions with_variant(MiVariant v) {
  MiDecoderOptions o;
  o.variant = v;
  return o;
}

// What calibrate() refuses the epochs with ("" when it calibrates).
std::string calibration_error(MiDecoder& decoder, const std::vector<Epoch>& epochs, kernel::RandomStream& rng) {
  try {
    decoder.calibrate(epochs, rng);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const MiVariant kVariants[] = {MiVariant::kClassical, MiVariant::kFilterBank, MiVariant::kMagnitudePhase};

}  // namespace

TEST(MiDecoder, InterfaceFacts) {
  const MiDecoder dec;
  EXPECT_EQ(dec.name(), "mi");
  EXPECT_EQ(dec.labels(), (std::vector<int>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(dec.window_s(), 1.0);
  EXPECT_DOUBLE_EQ(dec.processing_time_s(), 0.422);
  EXPECT_EQ(dec.preprocess().channels, (std::vector<std::string>{"C3", "C4", "Cz", "P3", "P4", "Pz"}));
  EXPECT_DOUBLE_EQ(dec.preprocess().band.f1_hz, 8.0);
  EXPECT_DOUBLE_EQ(dec.preprocess().band.f2_hz, 24.0);
  EXPECT_EQ(dec.classifier_name(), "svc");
  EXPECT_EQ(MiDecoder(with_variant(MiVariant::kFilterBank)).classifier_name(), "lda");
  EXPECT_THROW(MiDecoder(MiDecoderOptions{.classifier = "nope"}), std::invalid_argument);
}

TEST(MiDecoder, SyntheticLateralisedErdIsDecodedByEveryVariant) {
  auto rng = kernel::RandomStream::from_seed(11);
  const auto train = synthetic_set(40, rng);
  const auto test = synthetic_set(20, rng);
  for (MiVariant v : kVariants) {
    for (double analysis : {0.2, 1.0}) {
      MiDecoderOptions o = with_variant(v);
      o.analysis_s = analysis;
      MiDecoder dec(o);
      auto cal_rng = kernel::RandomStream::from_seed(5);
      dec.calibrate(train, cal_rng);
      EXPECT_GE(accuracy(dec, test), 95.0) << to_string(v) << " analysis_s " << analysis;
      // Left MI (C4 desynchronised) -> 1, right MI -> 2 (Table III): per class, not just overall.
      for (int label = 0; label < 3; ++label) {
        int right = 0, total = 0;
        for (const auto& e : test)
          if (e.label == label) {
            ++total;
            right += dec.decode(e.data).label == label ? 1 : 0;
          }
        EXPECT_GE(right, total - 2) << to_string(v) << " label " << label;
      }
      // Stage 2 alone on MI epochs.
      for (const auto& e : test) {
        if (e.label != 0) {
          EXPECT_EQ(dec.direction(e.data), e.label) << to_string(v);
        }
      }
    }
  }
}

// Issue 17: calibration epochs whose CSP covariance is singular (P4 recording exactly what C4
// records) are refused by every variant with the CSP's reason, not turned into filters of
// arbitrary size that would decide at random; the same set without the copy calibrates.
TEST(MiDecoder, ADuplicatedChannelFailsTheCalibrationWithItsReason) {
  auto rng = kernel::RandomStream::from_seed(17);
  const auto sound = synthetic_set(15, rng);
  auto duplicated = sound;
  for (Epoch& e : duplicated) e.data.row(4) = e.data.row(1);
  for (MiVariant v : kVariants) {
    SCOPED_TRACE(decoders::to_string(v));
    MiDecoder decoder(with_variant(v));
    const std::string message = calibration_error(decoder, duplicated, rng);
    EXPECT_NE(message.find("C_a + C_b is singular"), std::string::npos) << message;
    EXPECT_EQ(calibration_error(decoder, sound, rng), "");  // the same decoder, on sound epochs
  }
}

TEST(MiDecoder, OnlyTheLastAnalysisSecondsMatter) {
  auto rng = kernel::RandomStream::from_seed(12);
  MiDecoderOptions o = with_variant(MiVariant::kClassical);
  MiDecoder classical(o);
  const auto train = synthetic_set(30, rng);
  auto r1 = kernel::RandomStream::from_seed(1);
  classical.calibrate(train, r1);
  Eigen::MatrixXd w = train[4].data;
  const decoders::Decision before = classical.decode(w);
  w.leftCols(160).setConstant(1e3);  // the first 0.8 s is ignored by the classical variant
  const decoders::Decision after = classical.decode(w);
  EXPECT_EQ(before.label, after.label);
  EXPECT_EQ(before.score, after.score);
}

TEST(MiDecoder, JsonRoundTripGivesIdenticalDecisions) {
  auto rng = kernel::RandomStream::from_seed(13);
  const auto train = synthetic_set(25, rng);
  const auto test = synthetic_set(8, rng);
  for (MiVariant v : kVariants) {
    MiDecoder dec(with_variant(v));
    auto cal_rng = kernel::RandomStream::from_seed(3);
    dec.calibrate(train, cal_rng);
    MiDecoder back;
    back.load_json(nlohmann::json::parse(dec.to_json().dump()));
    EXPECT_EQ(back.options().variant, v);
    for (const auto& e : test) {
      const auto a = dec.decode(e.data), b = back.decode(e.data);
      EXPECT_EQ(a.label, b.label);
      EXPECT_EQ(a.score, b.score);
    }
  }
}

namespace {

struct SplitResult {
  double ca = 0.0;        // three-class (0, 1, 2), the full two-stage decoder
  double kappa = 0.0;
  double dir_ca = 0.0;    // stage 2 alone on the MI test windows (left vs right)
  double majority = 0.0;  // share of the most frequent test label, %
};

SplitResult evaluate_split(const MiDecoderOptions& o, const std::vector<Epoch>& epochs, int test_lo, int test_hi,
                           double* train_s = nullptr) {
  std::vector<Epoch> train, test;
  for (const auto& e : epochs) (e.group >= test_lo && e.group < test_hi ? test : train).push_back(e);
  MiDecoder dec(o);
  auto rng = kernel::RandomStream::from_seed(7);
  const auto t0 = std::chrono::steady_clock::now();
  dec.calibrate(train, rng);
  if (train_s) *train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ml::Labels truth, pred, dir_truth, dir_pred;
  int counts[3] = {0, 0, 0};
  for (const auto& e : test) {
    truth.push_back(e.label);
    pred.push_back(dec.decode(e.data).label);
    ++counts[e.label];
    if (e.label != 0) {
      dir_truth.push_back(e.label);
      dir_pred.push_back(dec.direction(e.data));
    }
  }
  const double majority = 100.0 * std::max({counts[0], counts[1], counts[2]}) / static_cast<double>(test.size());
  return {ml::accuracy_percent(truth, pred), ml::cohen_kappa(truth, pred), ml::accuracy_percent(dir_truth, dir_pred),
          majority};
}

}  // namespace

TEST(MiDecoder, SimulatedSessionsAreClearlyAboveChance) {
  const MiDecoder proto;
  for (std::uint64_t subject : {0u, 1u}) {
    const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kMi, subject);
    ASSERT_FALSE(epochs.empty());
    for (double analysis : {0.2, 1.0}) {
      MiDecoderOptions o;
      o.analysis_s = analysis;
      const SplitResult r = evaluate_split(o, epochs, 42, 60);
      std::printf("[mi] subject %llu MPCSP + RBF-SVM, analysis %.1f s, test reps 42-59: CA %.1f %% (majority class "
                  "%.1f %%), kappa %.2f, left/right %.1f %%\n",
                  static_cast<unsigned long long>(subject), analysis, r.ca, r.majority, r.kappa, r.dir_ca);
      // Three classes with about 5 : 1.5 : 1.5 test windows: the majority class alone gives
      // ~62 % CA and kappa 0, so kappa is the chance-corrected criterion. The 0.2 s segment of
      // Section V.C carries little ERD (40 samples, ~2 mu cycles); the full 1 s clearly more.
      EXPECT_GT(r.kappa, analysis < 0.5 ? 0.08 : 0.25) << "subject " << subject << " analysis " << analysis;
    }
  }
}

// The 7-instance split of Section V.E: repetitions 0-59 in 7 contiguous blocks, train on 6, test
// on the 7th, rotate; mean +- SD over the 7 folds, per subject, for the Table IV variants and the
// analysis segment 0.2 s vs the full 1 s.
TEST(MiDecoder, DISABLED_SevenInstanceEvaluation) {
  const MiDecoder proto;
  struct Config {
    const char* name;
    MiDecoderOptions options;
  };
  std::vector<Config> configs;
  auto add = [&](const char* name, MiVariant v, double analysis, std::string clf = "") {
    MiDecoderOptions o;
    o.variant = v;
    o.analysis_s = analysis;
    o.classifier = std::move(clf);
    configs.push_back({name, o});
  };
  add("classical+svc 0.2s", MiVariant::kClassical, 0.2);
  add("fbcsp+lda 0.2s", MiVariant::kFilterBank, 0.2);
  add("mpcsp+svc 0.2s", MiVariant::kMagnitudePhase, 0.2);
  add("classical+svc 1.0s", MiVariant::kClassical, 1.0);
  add("fbcsp+lda 1.0s", MiVariant::kFilterBank, 1.0);
  add("mpcsp+svc 1.0s", MiVariant::kMagnitudePhase, 1.0);
  std::map<std::string, std::vector<double>> mean_ca, mean_kappa, mean_time, mean_dir;
  const int reps = 60, blocks = 7;
  for (std::uint64_t subject = 0; subject < 10; ++subject) {
    const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kMi, subject, reps);
    for (const auto& c : configs) {
      std::vector<double> cas, kappas, dirs;
      double time_sum = 0.0;
      for (int b = 0; b < blocks; ++b) {
        const int lo = b * reps / blocks, hi = (b + 1) * reps / blocks;
        double t = 0.0;
        const SplitResult r = evaluate_split(c.options, epochs, lo, hi, &t);
        cas.push_back(r.ca);
        kappas.push_back(r.kappa);
        dirs.push_back(r.dir_ca);
        time_sum += t;
      }
      double m = 0.0, k = 0.0, sd = 0.0, dm = 0.0, dsd = 0.0;
      for (std::size_t i = 0; i < cas.size(); ++i) {
        m += cas[i] / blocks;
        k += kappas[i] / blocks;
        dm += dirs[i] / blocks;
      }
      for (double v : cas) sd += (v - m) * (v - m) / (blocks - 1);
      for (double v : dirs) dsd += (v - dm) * (v - dm) / (blocks - 1);
      std::printf("[mi7] subject %llu %-20s CA %5.1f +- %4.1f %%  kappa %.2f  L/R %5.1f +- %4.1f %%  train %.3f s\n",
                  static_cast<unsigned long long>(subject), c.name, m, std::sqrt(sd), k, dm, std::sqrt(dsd),
                  time_sum / blocks);
      mean_dir[c.name].push_back(dm);
      std::fflush(stdout);
      mean_ca[c.name].push_back(m);
      mean_kappa[c.name].push_back(k);
      mean_time[c.name].push_back(time_sum / blocks);
    }
  }
  for (const auto& c : configs) {
    double m = 0.0, k = 0.0, t = 0.0, dm = 0.0;
    for (std::size_t i = 0; i < mean_ca[c.name].size(); ++i) {
      dm += mean_dir[c.name][i] / 10.0;
      m += mean_ca[c.name][i] / 10.0;
      k += mean_kappa[c.name][i] / 10.0;
      t += mean_time[c.name][i] / 10.0;
    }
    std::printf("[mi7] MEAN %-20s CA %5.1f %%  kappa %.2f  L/R %5.1f %%  train %.3f s\n", c.name, m, k, dm, t);
  }
}

TEST(MiDecoder, EquationOneScreeningOnSimulatedSessions) {
  // Eq. (1) on a simulated calibration session: the screen leaves out the traces an artefact
  // (a blink, a chewing burst) or a strong spontaneous rhythm pushes outside 3 SD, but must not
  // starve any class. The counts are printed for the issue note.
  const MiDecoder proto;
  for (std::uint64_t subject : {0u, 1u}) {
    const auto epochs = decoders::testing::calibration_epochs_for(proto.preprocess(), run::EpochFamily::kMi, subject);
    MiDecoder dec;
    auto rng = kernel::RandomStream(kernel::StreamKey{.seed = 1, .subject = subject, .path = "test/mi/screening"});
    dec.calibrate(epochs, rng);
    const decoders::ScreeningReport& r = dec.screening();
    ASSERT_EQ(r.labels, (std::vector<int>{0, 1, 2}));
    std::printf("[mi] subject %llu eq. (1) kept: no MI %zu/%zu, left %zu/%zu, right %zu/%zu\n",
                static_cast<unsigned long long>(subject), r.kept[0], r.total[0], r.kept[1], r.total[1], r.kept[2], r.total[2]);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_GE(2 * r.kept[k], r.total[k]) << "label " << r.labels[k];
    EXPECT_LT(r.kept_all(), r.total_all());
  }
}
