// ERD/ERS measured on generated signal as in Pfurtscheller and Lopes da Silva (1999): band
// power (band-pass, square, average over trials) relative to a reference interval,
// ERD% = (A - R) / R * 100 (issue 3; paper 1 Fig. 9).
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/eeg_synth/eeg_test_support.hpp"

namespace bcisim::eeg {
namespace {

using kernel::Time;

struct ErdResult {
  double c3 = 0.0, c4 = 0.0;          // mean ERD % over the active interval
  double beta_rebound_c3 = 0.0, beta_rebound_c4 = 0.0;
};

// Trials of 10 s: rest [0, 3), MI [3, 7), rest [7, 10). Reference interval [0.3, 2.9) s, active
// interval [4.2, 7.0) s (after the ERD latency and build-up).
ErdResult measure(const SubjectProfile& p, MotorImagery kind, int trials, std::int64_t fs, std::uint64_t seed = 21) {
  EegGenerator g(test::montage_of(test::kPaper1Channels), fs, p, {seed, 4, 0}, test::no_blinks());
  const double trial_s = 10.0;
  for (int t = 0; t < trials; ++t) {
    const Time t0 = Time::from_s(10 * t);
    g.start_motor_imagery(kind, t0 + Time::from_s(3));
    g.stop_motor_imagery(t0 + Time::from_s(7));
  }
  const auto x = test::generate(g, static_cast<std::int64_t>(trials * trial_s) * fs);
  const int c3 = g.montage().index_of("C3"), c4 = g.montage().index_of("C4");
  auto erd = [&](int ch, double lo, double hi, double a0, double a1) {
    const auto y = test::bandpass(test::row(x, ch), lo, hi, static_cast<double>(fs));
    double ref = 0.0, act = 0.0;
    for (int t = 0; t < trials; ++t) {
      const auto base = static_cast<std::size_t>(t * trial_s * static_cast<double>(fs));
      for (auto k = static_cast<std::size_t>(0.3 * fs); k < static_cast<std::size_t>(2.9 * fs); ++k)
        ref += y[base + k] * y[base + k];
      for (auto k = static_cast<std::size_t>(a0 * fs); k < static_cast<std::size_t>(a1 * fs); ++k)
        act += y[base + k] * y[base + k];
    }
    ref /= (2.9 - 0.3);
    act /= (a1 - a0);
    return (act - ref) / ref * 100.0;
  };
  ErdResult r;
  const double mu_lo = p.mu_frequency_hz - 2.0, mu_hi = p.mu_frequency_hz + 2.0;
  r.c3 = erd(c3, mu_lo, mu_hi, 4.2, 7.0);
  r.c4 = erd(c4, mu_lo, mu_hi, 4.2, 7.0);
  const double b_lo = p.beta_frequency_hz - 4.0, b_hi = p.beta_frequency_hz + 4.0;
  const double e0 = 7.0 + p.ers_latency_s + 0.3, e1 = 7.0 + p.ers_latency_s + p.ers_duration_s;
  r.beta_rebound_c3 = erd(c3, b_lo, b_hi, e0, e1);
  r.beta_rebound_c4 = erd(c4, b_lo, b_hi, e0, e1);
  return r;
}

SubjectProfile mu_dominated() {
  // The hand focus dominates the mu band at C3/C4 (strong mu, weak alpha, background and
  // neighbouring foci), so that the scalp ERD can be compared with the configured focus depth;
  // with a typical profile the overlapping sources dilute the scalp ERD (see the third test).
  SubjectProfile p;
  p.mu_amplitude_uv = 15.0;
  p.alpha_amplitude_uv = 2.0;
  p.background_rms_uv = 4.0;
  p.motor_focus_share = 0.1;
  p.erd_mu_depth = 0.5;
  p.erd_ipsilateral_ratio = 0.2;
  return p;
}

TEST(Erd, RightHandImageryDesynchronisesMuAtC3) {
  const auto p = mu_dominated();
  const auto r = measure(p, MotorImagery::kRightHand, 300, 200);
  std::printf("ERD right-hand MI: C3 %.1f %%, C4 %.1f %% (configured depth %.0f %%); beta rebound C3 %+.1f %%\n", r.c3,
              r.c4, p.erd_mu_depth * 100, r.beta_rebound_c3);
  EXPECT_NEAR(-r.c3, p.erd_mu_depth * 100.0, 5.0);
  EXPECT_LT(-r.c4, 0.5 * -r.c3);
  EXPECT_GT(r.beta_rebound_c3, 15.0);  // ERS after the imagery ends
}

TEST(Erd, LeftHandImageryMirrorsToC4) {
  const auto p = mu_dominated();
  const auto r = measure(p, MotorImagery::kLeftHand, 300, 200);
  std::printf("ERD left-hand MI: C3 %.1f %%, C4 %.1f %% (configured depth %.0f %%)\n", r.c3, r.c4,
              p.erd_mu_depth * 100);
  EXPECT_NEAR(-r.c4, p.erd_mu_depth * 100.0, 5.0);
  EXPECT_LT(-r.c3, 0.5 * -r.c4);
}

TEST(Erd, TypicalSubjectShowsAShallowerScalpErd) {
  // With the population-mean profile the other rhythms dilute the scalp ERD (informational figure
  // for the report; the scalp ERD is still clearly lateralised).
  const SubjectProfile p;
  const auto r = measure(p, MotorImagery::kRightHand, 60, 200);
  std::printf("ERD right-hand MI, typical subject: C3 %.1f %%, C4 %.1f %% (focus depth %.0f %%)\n", r.c3, r.c4,
              p.erd_mu_depth * 100);
  EXPECT_LT(r.c3, -15.0);
  EXPECT_LT(r.c3, r.c4 - 8.0);
}

}  // namespace
}  // namespace bcisim::eeg
