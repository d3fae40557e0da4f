#include "models/dsp/zpk_transforms.hpp"

#include <complex>
#include <stdexcept>

namespace bcisim::dsp {
namespace {

using Complex = std::complex<double>;

int relative_degree(const Zpk& f) {
  if (f.poles.size() < f.zeros.size()) {
    throw std::invalid_argument("zpk transform: more zeros than poles (improper)");
  }
  return static_cast<int>(f.poles.size() - f.zeros.size());
}

// r -> r h +- sqrt((r h)^2 - wo^2) for the band transforms (h = bw/2 or its reciprocal form).
void split_roots(const std::vector<Complex>& roots, double wo, std::vector<Complex>& out) {
  const std::size_t n = roots.size();
  out.resize(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Complex s = std::sqrt(roots[i] * roots[i] - wo * wo);
    out[i] = roots[i] + s;
    out[i + n] = roots[i] - s;
  }
}

}  // namespace

Zpk lowpass_to_lowpass(const Zpk& prototype, double wo) {
  const int degree = relative_degree(prototype);
  Zpk out = prototype;
  for (auto& z : out.zeros) z *= wo;
  for (auto& p : out.poles) p *= wo;
  for (int i = 0; i < degree; ++i) out.gain *= wo;
  return out;
}

Zpk lowpass_to_highpass(const Zpk& prototype, double wo) {
  const int degree = relative_degree(prototype);
  Zpk out;
  for (const auto& z : prototype.zeros) out.zeros.push_back(wo / z);
  for (const auto& p : prototype.poles) out.poles.push_back(wo / p);
  for (int i = 0; i < degree; ++i) out.zeros.push_back(0.0);
  Complex num = 1.0;
  for (const auto& z : prototype.zeros) num *= -z;
  Complex den = 1.0;
  for (const auto& p : prototype.poles) den *= -p;
  out.gain = prototype.gain * (num / den).real();
  return out;
}

Zpk lowpass_to_bandpass(const Zpk& prototype, double wo, double bw) {
  const int degree = relative_degree(prototype);
  std::vector<Complex> z_lp;
  std::vector<Complex> p_lp;
  for (const auto& z : prototype.zeros) z_lp.push_back(z * bw / 2.0);
  for (const auto& p : prototype.poles) p_lp.push_back(p * bw / 2.0);
  Zpk out;
  split_roots(z_lp, wo, out.zeros);
  split_roots(p_lp, wo, out.poles);
  for (int i = 0; i < degree; ++i) out.zeros.push_back(0.0);
  out.gain = prototype.gain;
  for (int i = 0; i < degree; ++i) out.gain *= bw;
  return out;
}

Zpk lowpass_to_bandstop(const Zpk& prototype, double wo, double bw) {
  const int degree = relative_degree(prototype);
  std::vector<Complex> z_hp;
  std::vector<Complex> p_hp;
  for (const auto& z : prototype.zeros) z_hp.push_back((bw / 2.0) / z);
  for (const auto& p : prototype.poles) p_hp.push_back((bw / 2.0) / p);
  Zpk out;
  split_roots(z_hp, wo, out.zeros);
  split_roots(p_hp, wo, out.poles);
  for (int i = 0; i < degree; ++i) out.zeros.push_back(Complex(0.0, wo));
  for (int i = 0; i < degree; ++i) out.zeros.push_back(Complex(0.0, -wo));
  Complex num = 1.0;
  for (const auto& z : prototype.zeros) num *= -z;
  Complex den = 1.0;
  for (const auto& p : prototype.poles) den *= -p;
  out.gain = prototype.gain * (num / den).real();
  return out;
}

Zpk bilinear(const Zpk& analog, double fs) {
  const int degree = relative_degree(analog);
  const double fs2 = 2.0 * fs;
  Zpk out;
  Complex num = 1.0;
  Complex den = 1.0;
  for (const auto& z : analog.zeros) {
    out.zeros.push_back((fs2 + z) / (fs2 - z));
    num *= fs2 - z;
  }
  for (const auto& p : analog.poles) {
    out.poles.push_back((fs2 + p) / (fs2 - p));
    den *= fs2 - p;
  }
  for (int i = 0; i < degree; ++i) out.zeros.push_back(-1.0);
  out.gain = analog.gain * (num / den).real();
  return out;
}

}  // namespace bcisim::dsp
