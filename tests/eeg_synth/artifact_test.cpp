// Blinks and chewing EMG measured on generated signal (issue 3; paper 2 Sections 2.1.4, 2.2.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/eeg_synth/eeg_test_support.hpp"

namespace bcisim::eeg {
namespace {

using kernel::Time;

const std::vector<std::string> kPaper2Channels = {"FPz", "Fp1", "Fp2", "T7", "T8", "O1", "Oz", "O2"};

double band_power(const Eigen::MatrixXd& x, int ch, std::int64_t a, std::int64_t b, double lo, double hi, double fs) {
  const auto y = test::bandpass(test::row(x, ch), lo, hi, fs);
  double s = 0.0;
  for (std::int64_t k = a; k < b; ++k) s += y[static_cast<std::size_t>(k)] * y[static_cast<std::size_t>(k)];
  return s / static_cast<double>(b - a);
}

TEST(Blinks, FrontalFarAboveOccipital) {
  const std::int64_t fs = 512;  // paper 2's recording rate
  // Topography on the blink alone (ongoing EEG off), then visibility over a typical subject's EEG.
  SubjectProfile quiet = test::silent_profile();
  quiet.sensor_noise_uv = 1.0;
  for (const auto& p : {quiet, SubjectProfile{}}) {
    EegGenerator g(test::montage_of(kPaper2Channels), fs, p, {2, 1, 0}, test::no_blinks());
    for (int i = 0; i < 20; ++i) g.blink(Time::from_ms(1000 + 2000 * i), 150.0);
    const auto x = test::generate(g, 42 * fs);
    const int fpz = g.montage().index_of("FPz"), o1 = g.montage().index_of("O1"), oz = g.montage().index_of("Oz");
    // Blink-locked average, relative to the 100 ms before the blink.
    auto average = [&](int ch) {
      std::vector<double> avg(static_cast<std::size_t>(fs / 2), 0.0);
      for (int i = 0; i < 20; ++i) {
        const auto k0 = g.sample_at_or_after(Time::from_ms(1000 + 2000 * i));
        double base = 0.0;
        for (std::int64_t k = k0 - fs / 10; k < k0; ++k) base += x(ch, k);
        base /= static_cast<double>(fs / 10);
        for (std::int64_t k = 0; k < fs / 2; ++k) avg[static_cast<std::size_t>(k)] += (x(ch, k0 + k) - base) / 20.0;
      }
      return avg;
    };
    const auto a_fpz = average(fpz), a_o1 = average(o1), a_oz = average(oz);
    const auto peak = static_cast<std::size_t>(std::max_element(a_fpz.begin(), a_fpz.end()) - a_fpz.begin());
    const double front = a_fpz[peak], back = std::max(std::abs(a_o1[peak]), std::abs(a_oz[peak]));
    std::printf("Blink (150 uV at FPz)%s: FPz %.1f uV, occipital %.2f uV (ratio %.0f)\n",
                p.background_rms_uv > 0.0 ? ", typical subject" : ", blink only", front, back, front / back);
    EXPECT_NEAR(front, 150.0, 20.0);
    // Mastoid/ear-referenced blink propagation to occipital sites is a few per cent (Croft and
    // Barry 2000).
    if (p.background_rms_uv == 0.0) {
      EXPECT_GT(front, 10.0 * back);
    }
  }
}

TEST(Blinks, TripleBlinkSpacingAsConfigured) {
  const std::int64_t fs = 128;  // paper 2's real-time rate
  for (double spacing : {0.3, 0.5, 0.8}) {
    EegGenerator g(test::montage_of(kPaper2Channels), fs, SubjectProfile{}, {4, 2, 0}, test::no_blinks());
    const auto times = g.triple_blink(Time::from_s(2), spacing);
    EXPECT_EQ((times[1] - times[0]).ns(), std::llround(spacing * 1e9));
    const auto x = test::generate(g, 5 * fs);
    const int fpz = g.montage().index_of("FPz");
    // FPz band-passed 0.5-20 Hz against drift (the filter delays every peak alike), then the three
    // largest well-separated maxima (the blink peaks) from 1.8 s to 0.4 s after the third blink.
    const auto y = test::bandpass(test::row(x, fpz), 0.5, 20.0, static_cast<double>(fs));
    const auto search_end = static_cast<std::int64_t>((2.4 + 2.0 * spacing) * static_cast<double>(fs));
    std::vector<std::int64_t> peaks;
    std::vector<bool> used(static_cast<std::size_t>(x.cols()), false);
    for (int p = 0; p < 3; ++p) {
      std::int64_t best = -1;
      for (std::int64_t k = fs * 9 / 5; k < search_end; ++k)
        if (!used[static_cast<std::size_t>(k)] &&
            (best < 0 || y[static_cast<std::size_t>(k)] > y[static_cast<std::size_t>(best)]))
          best = k;
      peaks.push_back(best);
      for (std::int64_t k = best - fs / 5; k <= best + fs / 5; ++k) used[static_cast<std::size_t>(k)] = true;
    }
    std::sort(peaks.begin(), peaks.end());
    const double d1 = static_cast<double>(peaks[1] - peaks[0]) / fs, d2 = static_cast<double>(peaks[2] - peaks[1]) / fs;
    std::printf("Triple blink spacing %.2f s: measured %.3f, %.3f s\n", spacing, d1, d2);
    EXPECT_NEAR(d1, spacing, 0.04);  // blink durations vary by about 15 % from blink to blink
    EXPECT_NEAR(d2, spacing, 0.04);
  }
}

TEST(Blinks, SpontaneousBlinksArePoissonAtTheSubjectsRateAndLogged) {
  const std::int64_t fs = 128;
  SubjectProfile p;
  p.blink_rate_per_min = 15.0;
  EegGenerator g(test::montage_of(kPaper2Channels), fs, p, {8, 0, 0});  // spontaneous blinks on
  (void)test::generate(g, 600 * fs);
  const auto first = g.take_spontaneous_blinks();
  g.set_spontaneous_blinks(false, g.next_sample_time());
  (void)test::generate(g, 60 * fs);
  EXPECT_TRUE(g.take_spontaneous_blinks().empty());
  std::printf("Spontaneous blinks: %zu in 10 min at 15/min\n", first.size());
  EXPECT_NEAR(static_cast<double>(first.size()), 150.0, 3.0 * std::sqrt(150.0));
}

TEST(Chewing, TemporalEmgFarAboveRestLittleAtO1) {
  for (std::int64_t fs : {128, 512}) {
    EegGenerator g(test::montage_of(kPaper2Channels), fs, SubjectProfile{}, {6, 3, 0}, test::no_blinks());
    g.start_chewing(Time::from_s(10));
    g.stop_chewing(Time::from_s(20));
    const auto x = test::generate(g, 30 * fs);
    const int t7 = g.montage().index_of("T7"), t8 = g.montage().index_of("T8"), o1 = g.montage().index_of("O1");
    const double f = static_cast<double>(fs);
    const double hi = std::min(100.0, 0.45 * f);
    auto ratio = [&](int ch) {
      return band_power(x, ch, 11 * fs, 20 * fs, 25.0, hi, f) / band_power(x, ch, 1 * fs, 10 * fs, 25.0, hi, f);
    };
    const double r7 = ratio(t7), r8 = ratio(t8), ro1 = ratio(o1);
    // Chewing-induced power at O1 relative to that at T7 (the reference ears pick up a little).
    auto induced = [&](int ch) {
      return band_power(x, ch, 11 * fs, 20 * fs, 25.0, hi, f) - band_power(x, ch, 1 * fs, 10 * fs, 25.0, hi, f);
    };
    const double leak = induced(o1) / induced(t7);
    std::printf("Chewing at %lld Hz: 25-%.0f Hz power chewing/rest T7 %.0f, T8 %.0f, O1 %.2f; O1/T7 induced %.3f\n",
                static_cast<long long>(fs), hi, r7, r8, ro1, leak);
    EXPECT_GT(r7, 20.0);
    EXPECT_GT(r8, 20.0);
    EXPECT_LT(leak, 0.05);
    // The rest after chewing is quiet again.
    EXPECT_LT(band_power(x, t7, 21 * fs, 30 * fs, 25.0, hi, f), 2.0 * band_power(x, t7, 1 * fs, 10 * fs, 25.0, hi, f));
    // Bursts at the chewing rhythm (1-2 Hz): the envelope's spectrum peaks there.
    const auto y = test::bandpass(test::row(x, t7), 25.0, hi, f);
    std::vector<double> env;
    for (std::int64_t k = 10 * fs; k < 20 * fs; ++k) env.push_back(y[static_cast<std::size_t>(k)] * y[static_cast<std::size_t>(k)]);
    std::vector<double> freqs;
    for (double q = 0.5; q <= 4.0; q += 0.1) freqs.push_back(q);
    const auto psd = test::welch_psd(env, f, static_cast<int>(env.size()), freqs);
    const auto best = static_cast<std::size_t>(std::max_element(psd.begin(), psd.end()) - psd.begin());
    EXPECT_GE(freqs[best], 1.0);
    EXPECT_LE(freqs[best], 2.0);
  }
}

}  // namespace
}  // namespace bcisim::eeg
