// Generator contracts (issue 3): determinism, block independence, sampling rates, commands.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/eeg_synth/eeg_test_support.hpp"

namespace bcisim::eeg {
namespace {

using kernel::Time;

// Every source active: gaze, MI, chewing, ERPs, blinks (deliberate and spontaneous).
void script_everything(EegGenerator& g) {
  g.start_gaze(7.0, Time::from_ms(500));
  g.start_motor_imagery(MotorImagery::kRightHand, Time::from_s(1));
  g.stop_motor_imagery(Time::from_s(3));
  g.start_chewing(Time::from_ms(1500));
  g.stop_chewing(Time::from_s(4));
  (void)g.emit_erp(ErpKind::kP300, Time::from_ms(1200));
  (void)g.emit_erp(ErpKind::kErrP, Time::from_ms(2100));
  (void)g.triple_blink(Time::from_ms(2500), 0.4);
  g.start_gaze(12.0, Time::from_ms(3500));
}

Eigen::MatrixXd run(const SubjectProfile& p, GeneratorKey key, std::int64_t fs, std::int64_t n, std::int64_t chunk) {
  EegGenerator g(test::montage_of(test::kPaper1Channels), fs, p, key);
  script_everything(g);
  Eigen::MatrixXd out(g.channels(), n);
  for (std::int64_t done = 0; done < n;) {
    const std::int64_t m = std::min(chunk, n - done);
    g.generate(m, out.middleCols(done, m));
    done += m;
  }
  return out;
}

TEST(EegGenerator, SameKeySameSamplesWhateverTheBlockSizes) {
  const auto subjects = default_subjects();
  const auto a = run(subjects[2], {42, 2, 7}, 200, 1200, 1200);
  const auto b = run(subjects[2], {42, 2, 7}, 200, 1200, 1200);
  const auto c = run(subjects[2], {42, 2, 7}, 200, 1200, 37);  // odd chunking
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a == c);
}

TEST(EegGenerator, AnotherSubjectOrTrialGivesOtherSamples) {
  const auto subjects = default_subjects();
  const auto a = run(subjects[2], {42, 2, 7}, 200, 800, 256);
  const auto other_subject = run(subjects[3], {42, 3, 7}, 200, 800, 256);
  const auto other_trial = run(subjects[2], {42, 2, 8}, 200, 800, 256);
  EXPECT_GT((a - other_subject).norm(), 0.5 * a.norm());
  EXPECT_GT((a - other_trial).norm(), 0.5 * a.norm());
}

TEST(EegGenerator, AllSamplingRatesGiveFiniteMicrovoltsOfTheRightShape) {
  for (std::int64_t fs : {128, 200, 250, 512}) {
    EegGenerator g(test::montage_of(test::kNineteenChannels), fs, SubjectProfile{}, {1, 0, 0});
    script_everything(g);
    const auto x = test::generate(g, 5 * fs);
    ASSERT_EQ(x.rows(), 19);
    ASSERT_EQ(x.cols(), 5 * fs);
    EXPECT_TRUE(x.allFinite()) << fs;
    const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(x.size()));
    EXPECT_GT(rms, 3.0) << fs;
    EXPECT_LT(rms, 200.0) << fs;
    EXPECT_EQ(g.next_sample(), 5 * fs);
    EXPECT_EQ(g.next_sample_time(), Time::from_s(5));
  }
}

TEST(EegGenerator, CommandsTakeEffectAtTheFirstSampleAtOrAfterTheirTime) {
  const std::int64_t fs = 200;  // 5 ms per sample
  SubjectProfile p = test::silent_profile();
  EegGenerator g(test::montage_of({"FPz"}), fs, p, {1, 0, 0}, test::no_blinks());
  EXPECT_EQ(g.sample_at_or_after(Time::from_ns(5'000'000)), 1);
  EXPECT_EQ(g.sample_at_or_after(Time::from_ns(5'000'001)), 2);
  EXPECT_EQ(g.samples_until(Time::from_ms(1000)), 200);
  g.blink(Time::from_ns(10'000'001), 100.0);  // between samples 2 and 3 -> starts at sample 3
  const auto x = test::generate(g, 100);
  EXPECT_EQ(x(0, 3), 0.0);   // onset sample: the shape starts at 0
  EXPECT_GT(x(0, 4), 0.0);
  EXPECT_EQ(x(0, 2), 0.0);
  // A command for a time already generated takes effect at the next sample.
  g.blink(Time::from_ms(10), 100.0);
  const auto y = test::generate(g, 2);
  EXPECT_EQ(y(0, 0), 0.0);
  EXPECT_GT(y(0, 1), 0.0);
}

TEST(EegGenerator, RejectsBadArguments) {
  const auto m = test::montage_of(test::kPaper1Channels);
  EXPECT_THROW(EegGenerator(m, 0, SubjectProfile{}, {}), std::invalid_argument);
  GeneratorOptions o;
  o.line_frequency_hz = 55.0;
  EXPECT_THROW(EegGenerator(m, 200, SubjectProfile{}, {}, o), std::invalid_argument);
  EegGenerator g(m, 200, SubjectProfile{}, {});
  EXPECT_THROW(g.start_gaze(150.0, Time{}), std::invalid_argument);
  Eigen::MatrixXd wrong(3, 10);
  EXPECT_THROW(g.generate(10, wrong), std::invalid_argument);
  EXPECT_EQ(to_string(MotorImagery::kLeftElbow), "left_elbow");
  EXPECT_EQ(motor_imagery_from_string("right_shoulder"), MotorImagery::kRightShoulder);
  EXPECT_FALSE(motor_imagery_from_string("nose").has_value());
}

TEST(EegGenerator, ReferenceOptionsChangeTheMixing) {
  const std::int64_t fs = 200;
  GeneratorOptions avg = test::no_blinks();
  avg.reference = {ReferenceKind::kAverage, ""};
  EegGenerator g(test::montage_of(test::kNineteenChannels), fs, SubjectProfile{}, {1, 0, 0}, avg);
  SubjectProfile quiet = SubjectProfile{};
  quiet.sensor_noise_uv = 0.0;
  quiet.line_noise_uv = 0.0;
  EegGenerator h(test::montage_of(test::kNineteenChannels), fs, quiet, {1, 0, 0}, avg);
  const auto x = test::generate(h, 400);
  // Average reference without electrode-level noise: channels sum to zero at every sample.
  EXPECT_LT(x.colwise().sum().cwiseAbs().maxCoeff(), 1e-9 * x.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace bcisim::eeg
