// Dumps the canonical correlations of the CCA SSVEP decoder (models/decoders/cca_ssvep_decoder.hpp)
// as JSON on stdout for test_cca_oracle.py, which recomputes them with scipy / numpy and with
// sklearn.cross_decomposition.CCA. The windows are generated here from kernel RandomStreams and
// written into the dump, so Python sees exactly our numbers; it builds its own references.
//
//   cca_oracle_dump        JSON on stdout
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "engine/kernel/random.hpp"
#include "models/decoders/cca_ssvep_decoder.hpp"
#include "models/ml/json_matrix.hpp"

namespace {

using bcisim::decoders::CcaReferences;
using bcisim::kernel::RandomStream;
using nlohmann::json;

struct Case {
  int channels;
  double seconds;
  int harmonics;
  std::vector<double> stimulus_hz;
};

// Channels of white noise (sd 1) mixed across channels, plus an SSVEP at f_hz with harmonics
// 1..3 of amplitude amplitude / h, random phases and a per-channel gain (none if f_hz == 0).
Eigen::MatrixXd make_window(int channels, int samples, double fs, double f_hz, double amplitude, RandomStream& rng) {
  Eigen::MatrixXd noise(channels, samples);
  for (int c = 0; c < channels; ++c)
    for (int i = 0; i < samples; ++i) noise(c, i) = rng.normal();
  Eigen::MatrixXd mixing(channels, channels);
  for (int r = 0; r < channels; ++r)
    for (int c = 0; c < channels; ++c) mixing(r, c) = (r == c ? 1.0 : 0.0) + rng.normal(0.0, 0.3);
  Eigen::MatrixXd w = mixing * noise;
  if (f_hz > 0.0) {
    for (int h = 1; h <= 3; ++h) {
      const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
      for (int c = 0; c < channels; ++c) {
        const double gain = rng.uniform(0.5, 1.5);
        for (int i = 0; i < samples; ++i) {
          w(c, i) += gain * amplitude / h * std::sin(2.0 * std::numbers::pi * h * f_hz * i / fs + phase);
        }
      }
    }
  }
  // An offset per channel: CCA centres the rows.
  for (int c = 0; c < channels; ++c) w.row(c).array() += rng.uniform(-20.0, 20.0);
  return w;
}

}  // namespace

int main() {
  constexpr double kFs = 200.0;
  auto rng = RandomStream::from_seed(20060101);
  // 2 and 3 channels, 1 s and 2 s at 200 Hz, Nh = 2, 3, 5; 21 Hz at Nh = 5 (105 Hz skipped) and
  // 45 Hz at Nh = 3 (135 Hz skipped) exercise the Nyquist rule.
  const std::vector<Case> cases{{2, 1.0, 3, {7.0, 10.0, 12.0}},
                                {2, 1.0, 2, {7.0, 10.0, 12.0}},
                                {3, 2.0, 3, {7.0, 10.0, 12.0, 45.0}},
                                {3, 1.0, 5, {7.0, 10.0, 12.0, 21.0}},
                                {2, 2.0, 5, {6.0, 8.5, 15.0}}};
  json out = json::array();
  for (const Case& c : cases) {
    const int samples = static_cast<int>(std::lround(c.seconds * kFs));
    const CcaReferences refs(c.stimulus_hz, c.harmonics, kFs, samples);
    std::vector<int> kept;
    for (int k = 0; k < refs.frequency_count(); ++k) kept.push_back(refs.harmonics_kept(k));
    json windows = json::array();
    // Noise only, then a weak and a strong SSVEP at each stimulus frequency in turn.
    std::vector<std::pair<double, double>> signals{{0.0, 0.0}};
    for (double f : c.stimulus_hz) {
      signals.push_back({f, 0.3});
      signals.push_back({f, 2.0});
    }
    for (const auto& [f, amplitude] : signals) {
      const Eigen::MatrixXd x = make_window(c.channels, samples, kFs, f, amplitude, rng);
      windows.push_back({{"signal_hz", f}, {"amplitude", amplitude}, {"x", bcisim::ml::matrix_to_json(x)},
                         {"rho", bcisim::ml::vector_to_json(bcisim::decoders::cca_correlations(x, refs))}});
    }
    out.push_back({{"fs_hz", kFs}, {"channels", c.channels}, {"samples", samples}, {"harmonics", c.harmonics},
                   {"stimulus_hz", c.stimulus_hz}, {"harmonics_kept", kept}, {"windows", windows}});
  }
  // FBCCA (Chen et al. 2015): the decoder's sub-band filters and rho~ of some 1 s windows with
  // five harmonics, through the decoder's own correlations().
  const bcisim::decoders::CcaSsvepDecoder fbcca(bcisim::decoders::fbcca_options({}));
  json filters = json::array();
  for (const auto& sos : fbcca.sub_bands()) filters.push_back(bcisim::ml::matrix_to_json(sos));
  json fb_windows = json::array();
  for (const auto& [f, amplitude] : std::vector<std::pair<double, double>>{{0.0, 0.0}, {7.0, 0.5}, {10.0, 0.5}, {12.0, 0.5}, {12.0, 2.0}}) {
    const Eigen::MatrixXd x = make_window(2, fbcca.window_samples(), kFs, f, amplitude, rng);
    fb_windows.push_back({{"signal_hz", f}, {"x", bcisim::ml::matrix_to_json(x)}, {"rho_tilde", bcisim::ml::vector_to_json(fbcca.correlations(x))}});
  }
  const auto& o = fbcca.options();
  json fb{{"fs_hz", o.fs_hz}, {"stimulus_hz", o.stimulus_hz}, {"harmonics", o.harmonics}, {"sub_band_low_hz", o.sub_band_low_hz},
          {"sub_band_high_hz", o.sub_band_high_hz}, {"order", o.sub_band_order}, {"ripple_db", o.sub_band_ripple_db},
          {"weight_a", o.weight_a}, {"weight_b", o.weight_b}, {"sos", filters}, {"windows", fb_windows}};
  std::cout << json{{"cases", out}, {"fbcca", fb}}.dump() << "\n";
  return 0;
}
