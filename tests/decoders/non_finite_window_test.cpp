// Issue 17, numerical faults: a window holding a NaN or an infinity reaching a decoder. Every
// decoder the closed loop can put in place (each family's paper pipeline, its Table IV CSP
// variants, its reference and strongest methods, engine/run/decoding/decoder_catalog) answers
// such a window with decoders::rejected_window() (decision.rejected, label 0, score 0): no NaN
// score, no class picked by comparisons with NaN, no throw. A sound window of the same session
// is decided as usual, so the check cannot pass by rejecting everything. What the closed loop
// does with a rejected window is tested in tests/run/rakshit2020/numerical_faults_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "engine/run/decoding/calibration_session.hpp"
#include "engine/run/decoding/decoder_catalog.hpp"
#include "engine/scenario/scenario.hpp"
#include "models/decoders/decoder.hpp"
#include "models/decoders/preprocessor.hpp"

using namespace bcisim;
using Family = scenario::rakshit2020::DecoderFamily;

namespace {

// A short calibration session (7 repetitions) and small PSO runs: the decoders need only be
// calibrated, not good.
scenario::Scenario short_session(const std::string& file) {
  return scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/" + file,
                                 {"subjects.count=1", "calibration.repetitions=7", "decoders.pso.iterations=3", "decoders.pso.particles=4"});
}

struct Named {
  std::string name;
  run::DecoderFactory make;
};

std::vector<Named> every_decoder(const run::DecoderFamilyPlan& plan) {
  std::vector<Named> out{{plan.key + " (configured)", plan.configured}};
  for (const auto& v : plan.csp_variants) out.push_back({plan.key + " " + v.name, v.make});
  for (const auto& r : plan.references) out.push_back({plan.key + " " + r.name, r.make});
  return out;
}

// Calibrates every decoder of `family` on subject 0's session of `file` and checks a sound
// window, then the same window with a NaN, a +inf and a -inf in it.
void expect_non_finite_windows_rejected(const std::string& file, Family family) {
  const scenario::Scenario sc = short_session(file);
  const run::CalibrationRecording rec = run::record_calibration_session(sc, 0);
  const run::DecoderFamilyPlan plan = run::decoder_family_plan(sc, family);
  const auto decoders_of_family = every_decoder(plan);
  ASSERT_GE(decoders_of_family.size(), 2u) << plan.key;
  for (const Named& n : decoders_of_family) {
    SCOPED_TRACE(n.name);
    std::printf("[non-finite window] %s\n", n.name.c_str());
    auto decoder = n.make();
    const Eigen::MatrixXd pre = decoders::preprocess_offline(decoder->preprocess(), rec.data, rec.channels, rec.fs_hz);
    const auto epochs = run::calibration_epochs(rec.session, pre, rec.fs_hz, sc.rakshit2020.calibration.ssvep_frequencies, plan.epochs);
    ASSERT_FALSE(epochs.empty());
    auto rng = kernel::RandomStream::from_seed(3);
    decoder->calibrate(epochs, rng);

    const Eigen::MatrixXd sound = epochs.front().data;
    const decoders::Decision ok = decoder->decode(sound);
    EXPECT_FALSE(ok.rejected);
    EXPECT_TRUE(std::isfinite(ok.score));

    const Eigen::Index last_row = sound.rows() - 1, mid = sound.cols() / 2;
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
      for (const auto& [row, col] : std::vector<std::pair<Eigen::Index, Eigen::Index>>{{0, 0}, {last_row, mid}, {0, sound.cols() - 1}}) {
        Eigen::MatrixXd w = sound;
        w(row, col) = bad;
        decoders::Decision d;
        ASSERT_NO_THROW(d = decoder->decode(w)) << bad << " at " << row << "," << col;
        EXPECT_TRUE(d.rejected) << bad << " at " << row << "," << col;
        EXPECT_EQ(d.label, 0) << bad << " at " << row << "," << col;
        EXPECT_EQ(d.score, 0.0) << bad << " at " << row << "," << col;
      }
    }
  }
}

}  // namespace

TEST(NonFiniteWindow, EverySsvepDecoderRejectsIt) { expect_non_finite_windows_rejected("rakshit2020_calibration.yaml", Family::kSsvep); }

TEST(NonFiniteWindow, EveryMiDecoderRejectsIt) { expect_non_finite_windows_rejected("rakshit2020_calibration.yaml", Family::kMi); }

TEST(NonFiniteWindow, EveryP300DecoderRejectsIt) { expect_non_finite_windows_rejected("rakshit2020_calibration.yaml", Family::kP300); }

// The ErrP decoders on the MI+ErrP person's sessions (FCz recorded, crossings elicit an ErrP).
TEST(NonFiniteWindow, EveryErrpDecoderRejectsIt) { expect_non_finite_windows_rejected("rakshit2020_errp_decoders.yaml", Family::kErrp); }

TEST(NonFiniteWindow, TheRejectedDecisionIsLabelZeroScoreZero) {
  const decoders::Decision d = decoders::rejected_window();
  EXPECT_TRUE(d.rejected);
  EXPECT_EQ(d.label, 0);
  EXPECT_EQ(d.score, 0.0);
  EXPECT_FALSE(decoders::Decision{}.rejected);  // a decision is a decision unless a decoder says otherwise
  Eigen::MatrixXd w = Eigen::MatrixXd::Ones(2, 3);
  EXPECT_TRUE(decoders::finite_window(w));
  w(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(decoders::finite_window(w));
}
