// SSVEP measured on generated signal (issue 3): peaks at f, 2f, 3f at O1/O2 while gazing, none
// at f otherwise; for the three LEDs of paper 1 (Table II: 7, 10, 12 Hz).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/eeg_synth/eeg_test_support.hpp"

namespace bcisim::eeg {
namespace {

using kernel::Time;

class SsvepAtFrequency : public ::testing::TestWithParam<double> {};

TEST_P(SsvepAtFrequency, HarmonicPeaksAtO1O2OnlyWhileGazing) {
  const double f = GetParam();
  const std::int64_t fs = 200;  // paper 1
  EegGenerator g(test::montage_of(test::kPaper1Channels), fs, SubjectProfile{}, {7, 0, 1}, test::no_blinks());
  const int o1 = g.montage().index_of("O1"), o2 = g.montage().index_of("O2");
  // 40 s of rest, then 40 s of gaze (the first 2 s of the gaze, the build-up, are left out).
  const auto rest = test::generate(g, 40 * fs);
  g.start_gaze(f, g.next_sample_time());
  (void)test::generate(g, 2 * fs);
  const auto gaze = test::generate(g, 40 * fs);
  const auto x_rest = test::mean_rows(rest, o1, o2);
  const auto x_gaze = test::mean_rows(gaze, o1, o2);
  const int seg = 4 * static_cast<int>(fs);  // 0.25 Hz resolution
  const double s1 = test::snr_at(x_gaze, fs, f, seg), s2 = test::snr_at(x_gaze, fs, 2 * f, seg),
               s3 = test::snr_at(x_gaze, fs, 3 * f, seg), r1 = test::snr_at(x_rest, fs, f, seg);
  std::printf("SSVEP %.0f Hz at O1/O2 (peak / neighbours): f %.1f (%.1f dB), 2f %.1f, 3f %.1f; rest at f %.2f\n", f, s1,
              10 * std::log10(s1), s2, s3, r1);
  EXPECT_GT(s1, 4.0);  // > 6 dB above the neighbouring spectrum (paper 1 Table XIII: 7.8-10.9 dB)
  EXPECT_GT(s2, 2.5);
  EXPECT_GT(s3, 2.0);
  EXPECT_LT(r1, 2.0);  // at 10 Hz the rest spectrum has the alpha peak, but no line
  EXPECT_LT(r1, s1 / 2.5);
}

INSTANTIATE_TEST_SUITE_P(Paper1Leds, SsvepAtFrequency, ::testing::Values(7.0, 10.0, 12.0));

TEST(Ssvep, BuildsUpAfterTheOnsetLatencyAndFadesAfterGaze) {
  const std::int64_t fs = 250;
  SubjectProfile p = test::silent_profile();
  p.ssvep_amplitude_uv = 3.0;
  p.ssvep_amplitude_jitter = 0.0;
  p.ssvep_latency_s = 0.12;
  p.ssvep_rise_time_s = 0.3;
  EegGenerator g(test::montage_of({"Oz"}), fs, p, {1, 0, 0}, test::no_blinks());
  g.start_gaze(10.0, Time::from_s(1));
  g.stop_gaze(Time::from_s(4));
  const auto x = test::generate(g, 6 * fs);
  auto peak_abs = [&](double t0, double t1) {
    double m = 0.0;
    for (auto k = static_cast<Eigen::Index>(t0 * fs); k < static_cast<Eigen::Index>(t1 * fs); ++k)
      m = std::max(m, std::abs(x(0, k)));
    return m;
  };
  EXPECT_EQ(peak_abs(0.0, 1.12), 0.0);                 // nothing before gaze onset + latency
  const double steady = peak_abs(3.0, 4.0);
  EXPECT_GT(steady, 1.0);
  EXPECT_LT(peak_abs(1.12, 1.32), 0.6 * steady);        // still building up (first-order rise)
  EXPECT_GT(peak_abs(2.2, 2.5), 0.9 * peak_abs(3.0, 3.3));
  EXPECT_LT(peak_abs(5.0, 6.0), 0.01 * steady);         // faded after gaze offset
}

}  // namespace
}  // namespace bcisim::eeg
