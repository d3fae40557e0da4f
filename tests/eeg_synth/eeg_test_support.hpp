#pragma once
// Test support for eeg_synth: spectra (Welch), band power envelopes, generator helpers.
// Measurements here are deliberately simple and independent of the generator's internals.
#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "eeg_synth/biquad.hpp"
#include "eeg_synth/eeg_generator.hpp"
#include "eeg_synth/montage.hpp"

namespace bcisim::eeg::test {

// Paper 1's nine channels (Section III).
inline const std::vector<std::string> kPaper1Channels = {"Fz", "C3", "C4", "Cz", "P3", "P4", "Pz", "O1", "O2"};
inline const std::vector<std::string> kNineteenChannels = {"Fp1", "Fp2", "F7", "F3", "Fz", "F4", "F8",
                                                           "T7",  "C3",  "Cz", "C4", "T8", "P7", "P3",
                                                           "Pz",  "P4",  "P8", "O1", "O2"};

// Welch PSD (uV^2/Hz, one-sided) at arbitrary frequencies: Hann window, 50 % overlap, the DFT
// evaluated directly at each frequency (no FFT needed for a few hundred frequencies).
inline std::vector<double> welch_psd(std::span<const double> x, double fs, int segment, std::span<const double> freqs) {
  std::vector<double> w(static_cast<std::size_t>(segment));
  double wss = 0.0;
  for (int n = 0; n < segment; ++n) {
    w[static_cast<std::size_t>(n)] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * n / segment);
    wss += w[static_cast<std::size_t>(n)] * w[static_cast<std::size_t>(n)];
  }
  std::vector<double> psd(freqs.size(), 0.0);
  int count = 0;
  std::vector<double> seg(static_cast<std::size_t>(segment));
  for (std::size_t start = 0; start + static_cast<std::size_t>(segment) <= x.size(); start += static_cast<std::size_t>(segment / 2)) {
    double mean = 0.0;
    for (int n = 0; n < segment; ++n) mean += x[start + static_cast<std::size_t>(n)];
    mean /= segment;
    for (int n = 0; n < segment; ++n)
      seg[static_cast<std::size_t>(n)] = (x[start + static_cast<std::size_t>(n)] - mean) * w[static_cast<std::size_t>(n)];
    for (std::size_t i = 0; i < freqs.size(); ++i) {
      const double dw = 2.0 * std::numbers::pi * freqs[i] / fs;
      double re = 0.0, im = 0.0;
      for (int n = 0; n < segment; ++n) {
        re += seg[static_cast<std::size_t>(n)] * std::cos(dw * n);
        im -= seg[static_cast<std::size_t>(n)] * std::sin(dw * n);
      }
      psd[i] += 2.0 * (re * re + im * im) / (fs * wss);
    }
    ++count;
  }
  for (auto& p : psd) p /= count;
  return psd;
}

inline std::vector<double> row(const Eigen::MatrixXd& m, int r) {
  std::vector<double> v(static_cast<std::size_t>(m.cols()));
  for (Eigen::Index i = 0; i < m.cols(); ++i) v[static_cast<std::size_t>(i)] = m(r, i);
  return v;
}

// Mean of two rows.
inline std::vector<double> mean_rows(const Eigen::MatrixXd& m, int a, int b) {
  std::vector<double> v(static_cast<std::size_t>(m.cols()));
  for (Eigen::Index i = 0; i < m.cols(); ++i) v[static_cast<std::size_t>(i)] = 0.5 * (m(a, i) + m(b, i));
  return v;
}

// Peak-to-neighbour ratio at f: PSD at f over the mean PSD from f-1.5 to f-0.5 Hz and f+0.5 to
// f+1.5 Hz (0.25 Hz grid).
inline double snr_at(std::span<const double> x, double fs, double f, int segment) {
  std::vector<double> freqs = {f};
  for (double d = 0.5; d <= 1.5001; d += 0.25) {
    freqs.push_back(f - d);
    freqs.push_back(f + d);
  }
  const auto p = welch_psd(x, fs, segment, freqs);
  double nb = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) nb += p[i];
  return p[0] / (nb / static_cast<double>(p.size() - 1));
}

// Band-pass by fourth-order Butterworth high-pass and low-pass cascades (zero initial state).
inline std::vector<double> bandpass(std::span<const double> x, double lo, double hi, double fs) {
  std::vector<Biquad> f = {Biquad::butterworth_highpass(lo, fs), Biquad::butterworth_highpass(lo, fs),
                           Biquad::butterworth_lowpass(hi, fs), Biquad::butterworth_lowpass(hi, fs)};
  std::vector<double> y(x.begin(), x.end());
  for (auto& v : y)
    for (auto& b : f) v = b.step(v);
  return y;
}

inline Eigen::MatrixXd generate(EegGenerator& g, std::int64_t n) {
  Eigen::MatrixXd out(g.channels(), n);
  g.generate(n, out);
  return out;
}

inline Montage montage_of(const std::vector<std::string>& names) { return make_montage(names); }

// A profile with every ongoing rhythm, artefact and noise source off (to look at one source).
inline SubjectProfile silent_profile() {
  SubjectProfile p;
  p.background_rms_uv = 0.0;
  p.sensor_noise_uv = 0.0;
  p.line_noise_uv = 0.0;
  p.alpha_amplitude_uv = 0.0;
  p.mu_amplitude_uv = 0.0;
  p.beta_amplitude_uv = 0.0;
  return p;
}

inline GeneratorOptions no_blinks() {
  GeneratorOptions o;
  o.spontaneous_blinks = false;
  return o;
}

}  // namespace bcisim::eeg::test
