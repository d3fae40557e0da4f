#include "models/dsp/discrete_wavelet.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace bcisim::dsp {

namespace {

using LongComplex = std::complex<long double>;

// ---- Daubechies filters by spectral factorisation ---------------------------------------------

// p(y) for monic coefficients (coeffs[k] multiplies y^k, coeffs.back() == 1), Horner.
LongComplex evaluate(const std::vector<long double>& coeffs, LongComplex y) {
  LongComplex value = 0.0L;
  for (std::size_t k = coeffs.size(); k-- > 0;) value = value * y + coeffs[k];
  return value;
}

LongComplex evaluate_derivative(const std::vector<long double>& coeffs, LongComplex y) {
  LongComplex value = 0.0L;
  for (std::size_t k = coeffs.size(); k-- > 1;) value = value * y + static_cast<long double>(k) * coeffs[k];
  return value;
}

// All roots of a monic real polynomial by the Durand-Kerner (Weierstrass) simultaneous iteration
// in extended precision, each then polished by Newton steps on the polynomial itself. Degrees
// here are at most kMaxDaubechiesOrder - 1 with well-separated roots, where the iteration
// converges from the classical non-symmetric starting points (0.4 + 0.9i)^k.
std::vector<LongComplex> polynomial_roots(const std::vector<long double>& monic) {
  const std::size_t degree = monic.size() - 1;
  std::vector<LongComplex> roots(degree);
  long double radius = 1.0L;  // Cauchy's bound: every root has |y| <= 1 + max |a_k|
  for (std::size_t k = 0; k < degree; ++k) radius = std::max(radius, 1.0L + std::fabs(monic[k]));
  const LongComplex seed(0.4L, 0.9L);
  LongComplex power = 1.0L;
  for (std::size_t k = 0; k < degree; ++k) {
    roots[k] = power * (radius / 2.0L);
    power *= seed;
  }
  for (int iteration = 0; iteration < 2000; ++iteration) {
    long double largest_step = 0.0L;
    for (std::size_t k = 0; k < degree; ++k) {
      LongComplex denominator = 1.0L;
      for (std::size_t j = 0; j < degree; ++j) {
        if (j != k) denominator *= roots[k] - roots[j];
      }
      const LongComplex step = evaluate(monic, roots[k]) / denominator;
      roots[k] -= step;
      largest_step = std::max(largest_step, std::abs(step) / std::max(1.0L, std::abs(roots[k])));
    }
    if (largest_step < 1e-19L) break;
  }
  for (LongComplex& root : roots) {
    for (int newton = 0; newton < 3; ++newton) {
      const LongComplex slope = evaluate_derivative(monic, root);
      if (std::abs(slope) == 0.0L) break;
      root -= evaluate(monic, root) / slope;
    }
  }
  return roots;
}

// coefficients of poly(w) * (c0 + c1 w)
void multiply_by_linear(std::vector<LongComplex>& poly, LongComplex c0, LongComplex c1) {
  poly.push_back(0.0L);
  for (std::size_t k = poly.size(); k-- > 0;) poly[k] = poly[k] * c0 + (k > 0 ? poly[k - 1] * c1 : 0.0L);
}

DiscreteWavelet make_daubechies(int order) {
  // P(y) = sum_{k=0}^{order-1} C(order-1+k, k) y^k (Daubechies 1992, eq. 6.1.7), made monic.
  std::vector<long double> p(static_cast<std::size_t>(order));
  long double binomial = 1.0L;  // C(order-1+k, k), built by the ratio (order-1+k)/k
  for (int k = 0; k < order; ++k) {
    if (k > 0) binomial = binomial * static_cast<long double>(order - 1 + k) / static_cast<long double>(k);
    p[static_cast<std::size_t>(k)] = binomial;
  }
  const long double leading = p.back();
  for (long double& c : p) c /= leading;

  // H(w), w = z^-1: (1 + w)^order (the vanishing moments) times, per root y_k of P, the factor
  // (1 - z_k w) with z_k the root of z + 1/z = 2 - 4 y_k inside the unit circle (extremal phase).
  std::vector<LongComplex> h(1, 1.0L);
  for (int k = 0; k < order; ++k) multiply_by_linear(h, 1.0L, 1.0L);
  if (order > 1) {
    for (const LongComplex& y : polynomial_roots(p)) {
      const LongComplex b = 2.0L - 4.0L * y;  // z^2 - b z + 1 = 0, roots z and 1/z
      const LongComplex s = std::sqrt(b * b - 4.0L);
      // The larger root without cancellation, then the smaller one as its reciprocal.
      const LongComplex large = std::abs(b + s) >= std::abs(b - s) ? (b + s) / 2.0L : (b - s) / 2.0L;
      multiply_by_linear(h, 1.0L, -1.0L / large);
    }
  }
  // Conjugate pairs make H real; normalise so that sum h = H(1) = sqrt(2) (orthonormal bank).
  long double sum = 0.0L;
  for (const LongComplex& c : h) sum += c.real();
  const std::size_t length = h.size();
  std::vector<long double> scaling(length);
  for (std::size_t k = 0; k < length; ++k) scaling[k] = h[k].real() * std::sqrt(2.0L) / sum;

  // pywt's arrangement: rec_lo = h, dec_lo = reversed h, rec_hi[k] = (-1)^k h[L-1-k],
  // dec_hi = reversed rec_hi = (-1)^(k+1) h[k] (quadrature mirror filters).
  DiscreteWavelet w;
  w.name = "db" + std::to_string(order);
  w.dec_lo.resize(length);
  w.dec_hi.resize(length);
  w.rec_lo.resize(length);
  w.rec_hi.resize(length);
  for (std::size_t k = 0; k < length; ++k) {
    const long double alternating = k % 2 == 0 ? 1.0L : -1.0L;
    w.rec_lo[k] = static_cast<double>(scaling[k]);
    w.dec_lo[k] = static_cast<double>(scaling[length - 1 - k]);
    w.rec_hi[k] = static_cast<double>(alternating * scaling[length - 1 - k]);
    w.dec_hi[k] = static_cast<double>(-alternating * scaling[k]);
  }
  return w;
}

// ---- extension and the two filter kernels ----------------------------------------------------

// Index into x of the extended sample x_ext[m] for the non-periodization modes, or -1 for a zero
// (kZero). Written for any m, so a filter longer than the signal wraps repeatedly, as pywt does
// (symmetric: period 2N; reflect: period 2N - 2).
int extended_index(int m, int n, WaveletExtension mode) {
  if (m >= 0 && m < n) return m;
  switch (mode) {
    case WaveletExtension::kZero:
      return -1;
    case WaveletExtension::kConstant:
      return m < 0 ? 0 : n - 1;
    case WaveletExtension::kPeriodic: {
      const int r = m % n;
      return r < 0 ? r + n : r;
    }
    case WaveletExtension::kSymmetric: {
      const int period = 2 * n;
      int r = m % period;
      if (r < 0) r += period;
      return r < n ? r : period - 1 - r;
    }
    case WaveletExtension::kReflect: {
      if (n == 1) return 0;  // one sample reflects onto itself (pywt 1.1.1 never returns here)
      const int period = 2 * n - 2;
      int r = m % period;
      if (r < 0) r += period;
      return r < n ? r : period - r;
    }
    case WaveletExtension::kPeriodization:
      break;  // handled by its own kernel
  }
  return -1;
}

// One analysis level: both bands at once (one pass over the window). a and d hold
// dwt_coefficient_count(n, L, mode) values each.
void analysis_level(const double* x, int n, const DiscreteWavelet& w, WaveletExtension mode, double* a,
                    double* d) {
  const int taps = w.filter_length();
  const double* lo = w.dec_lo.data();
  const double* hi = w.dec_hi.data();
  const int count = dwt_coefficient_count(n, taps, mode);
  if (mode == WaveletExtension::kPeriodization) {
    const int padded = n + n % 2;  // odd n: x[n] := x[n-1]
    for (int o = 0; o < count; ++o) {
      const int top = taps / 2 + 2 * o;
      double sum_a = 0.0;
      double sum_d = 0.0;
      if (top < n && top - taps + 1 >= 0) {  // interior: no wrap
        for (int j = 0; j < taps; ++j) {
          sum_a += lo[j] * x[top - j];
          sum_d += hi[j] * x[top - j];
        }
      } else {
        for (int j = 0; j < taps; ++j) {
          int m = (top - j) % padded;
          if (m < 0) m += padded;
          const double v = x[m < n ? m : n - 1];
          sum_a += lo[j] * v;
          sum_d += hi[j] * v;
        }
      }
      a[o] = sum_a;
      d[o] = sum_d;
    }
    return;
  }
  for (int o = 0; o < count; ++o) {
    const int top = 2 * o + 1;
    double sum_a = 0.0;
    double sum_d = 0.0;
    if (top < n && top - taps + 1 >= 0) {
      for (int j = 0; j < taps; ++j) {
        sum_a += lo[j] * x[top - j];
        sum_d += hi[j] * x[top - j];
      }
    } else {
      for (int j = 0; j < taps; ++j) {
        const int k = extended_index(top - j, n, mode);
        if (k < 0) continue;
        sum_a += lo[j] * x[k];
        sum_d += hi[j] * x[k];
      }
    }
    a[o] = sum_a;
    d[o] = sum_d;
  }
}

int synthesis_length(int n_coefficients, int taps, WaveletExtension mode) {
  return mode == WaveletExtension::kPeriodization ? 2 * n_coefficients : 2 * n_coefficients - taps + 2;
}

// One synthesis level (the adjoint of analysis_level), into out of synthesis_length() samples.
void synthesis_level(const double* a, const double* d, int count, const DiscreteWavelet& w,
                     WaveletExtension mode, double* out) {
  const int taps = w.filter_length();
  const double* lo = w.rec_lo.data();
  const double* hi = w.rec_hi.data();
  const int length = synthesis_length(count, taps, mode);
  for (int t = 0; t < length; ++t) out[t] = 0.0;
  if (mode == WaveletExtension::kPeriodization) {
    for (int o = 0; o < count; ++o) {
      const int start = 2 * o + 1 - taps / 2;
      for (int m = 0; m < taps; ++m) {
        int t = (start + m) % length;
        if (t < 0) t += length;
        out[t] += a[o] * lo[m] + d[o] * hi[m];
      }
    }
    return;
  }
  for (int o = 0; o < count; ++o) {
    const int start = 2 * o - (taps - 2);
    for (int m = 0; m < taps; ++m) {
      const int t = start + m;
      if (t >= 0 && t < length) out[t] += a[o] * lo[m] + d[o] * hi[m];
    }
  }
}

double sum_of_squares(const Eigen::VectorXd& c) { return c.squaredNorm(); }

// Sum over [A_n, D_n, ..., D1], in that order, so that both energy functions divide by the very
// same number.
double total_energy(const WaveletDecomposition& decomposition) {
  double total = sum_of_squares(decomposition.approximation);
  for (const Eigen::VectorXd& d : decomposition.details) total += sum_of_squares(d);
  return total;
}

void check_level(int n_samples, const DiscreteWavelet& wavelet, int level) {
  if (n_samples < 1) throw std::invalid_argument("wavedec: empty signal");
  const int max_level = dwt_max_level(n_samples, wavelet.filter_length());
  if (level < 1 || level > max_level) {
    throw std::invalid_argument("wavedec: level " + std::to_string(level) + " outside 1.." +
                                std::to_string(max_level) + " (dwt_max_level of " + std::to_string(n_samples) +
                                " samples with " + wavelet.name + ")");
  }
}

}  // namespace

const DiscreteWavelet& daubechies(int order) {
  if (order < 1 || order > kMaxDaubechiesOrder) {
    throw std::invalid_argument("daubechies: order " + std::to_string(order) + " outside 1.." +
                                std::to_string(kMaxDaubechiesOrder));
  }
  static const std::array<DiscreteWavelet, kMaxDaubechiesOrder> table = [] {
    std::array<DiscreteWavelet, kMaxDaubechiesOrder> t;
    for (int k = 1; k <= kMaxDaubechiesOrder; ++k) t[static_cast<std::size_t>(k - 1)] = make_daubechies(k);
    return t;
  }();
  return table[static_cast<std::size_t>(order - 1)];
}

int dwt_coefficient_count(int n_samples, int filter_length, WaveletExtension mode) {
  if (n_samples < 1 || filter_length < 1) throw std::invalid_argument("dwt_coefficient_count: N and L must be >= 1");
  if (mode == WaveletExtension::kPeriodization) return (n_samples + 1) / 2;
  return (n_samples + filter_length - 1) / 2;
}

int dwt_max_level(int n_samples, int filter_length) {
  if (filter_length < 2) throw std::invalid_argument("dwt_max_level: filter length must be >= 2 (pywt: invalid)");
  if (n_samples < 0) throw std::invalid_argument("dwt_max_level: negative length");
  if (n_samples < filter_length - 1) return 0;
  int ratio = n_samples / (filter_length - 1);  // floor(log2(floor(a))) == floor(log2(a)), a >= 1
  int level = 0;
  while (ratio > 1) {
    ratio /= 2;
    ++level;
  }
  return level;
}

DwtLevel dwt(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet, WaveletExtension mode) {
  if (x.size() < 1) throw std::invalid_argument("dwt: empty signal");
  const int n = static_cast<int>(x.size());
  const int count = dwt_coefficient_count(n, wavelet.filter_length(), mode);
  DwtLevel out;
  out.approximation.resize(count);
  out.detail.resize(count);
  analysis_level(x.data(), n, wavelet, mode, out.approximation.data(), out.detail.data());
  return out;
}

Eigen::VectorXd idwt(const Eigen::Ref<const Eigen::VectorXd>& approximation,
                     const Eigen::Ref<const Eigen::VectorXd>& detail, const DiscreteWavelet& wavelet,
                     WaveletExtension mode) {
  if (approximation.size() != detail.size()) {
    throw std::invalid_argument("idwt: approximation and detail differ in length");
  }
  const int count = static_cast<int>(approximation.size());
  const int length = count < 1 ? 0 : synthesis_length(count, wavelet.filter_length(), mode);
  if (length < 1) throw std::invalid_argument("idwt: too few coefficients for " + wavelet.name);
  Eigen::VectorXd out(length);
  synthesis_level(approximation.data(), detail.data(), count, wavelet, mode, out.data());
  return out;
}

const Eigen::VectorXd& WaveletDecomposition::detail(int level) const {
  if (level < 1 || level > levels()) {
    throw std::invalid_argument("WaveletDecomposition::detail: level " + std::to_string(level) + " outside 1.." +
                                std::to_string(levels()));
  }
  return details[static_cast<std::size_t>(levels() - level)];
}

WaveletDecomposition wavedec(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet, int level,
                             WaveletExtension mode) {
  WaveletDecomposition out;
  WaveletWorkspace workspace;
  wavedec(x, wavelet, level, mode, out, workspace);
  return out;
}

void wavedec(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet, int level,
             WaveletExtension mode, WaveletDecomposition& out, WaveletWorkspace& workspace) {
  check_level(static_cast<int>(x.size()), wavelet, level);
  out.details.resize(static_cast<std::size_t>(level));
  const double* input = x.data();
  int n = static_cast<int>(x.size());
  for (int k = 1; k <= level; ++k) {
    // Level k reads level k-1's approximation from one buffer and writes the other. A buffer
    // serves levels of different lengths (buffer 0: levels 1, 3, ...), so it only ever grows and
    // the level uses its head: resizing it to each level's length would reallocate it twice per
    // call (found by the sanitizer build, whose allocator does not hand the freed block back).
    Eigen::VectorXd& approximation = workspace.buffer[(k - 1) % 2];
    Eigen::VectorXd& detail = out.details[static_cast<std::size_t>(level - k)];
    const int count = dwt_coefficient_count(n, wavelet.filter_length(), mode);
    if (approximation.size() < count) approximation.resize(count);
    detail.resize(count);  // no-op (no allocation) when the size is unchanged
    analysis_level(input, n, wavelet, mode, approximation.data(), detail.data());
    input = approximation.data();
    n = count;
  }
  out.approximation = workspace.buffer[(level - 1) % 2].head(n);  // reuses out's buffer at equal size
}

Eigen::VectorXd waverec(const WaveletDecomposition& decomposition, const DiscreteWavelet& wavelet,
                        WaveletExtension mode) {
  if (decomposition.levels() < 1) throw std::invalid_argument("waverec: no detail levels");
  Eigen::VectorXd approximation = decomposition.approximation;
  for (const Eigen::VectorXd& detail : decomposition.details) {
    if (approximation.size() == detail.size() + 1) {
      approximation.conservativeResize(detail.size());  // pywt: a = a[:len(d)]
    } else if (approximation.size() != detail.size()) {
      throw std::invalid_argument("waverec: coefficient length mismatch");
    }
    approximation = idwt(approximation, detail, wavelet, mode);
  }
  return approximation;
}

Eigen::VectorXd relative_energy_percent(const WaveletDecomposition& decomposition) {
  Eigen::VectorXd percent(decomposition.levels() + 1);
  percent(0) = sum_of_squares(decomposition.approximation);
  for (int i = 0; i < decomposition.levels(); ++i) {
    percent(i + 1) = sum_of_squares(decomposition.details[static_cast<std::size_t>(i)]);
  }
  const double total = total_energy(decomposition);
  if (total == 0.0) return Eigen::VectorXd::Zero(percent.size());  // nothing to distribute
  for (Eigen::Index i = 0; i < percent.size(); ++i) percent(i) = 100.0 * percent(i) / total;
  return percent;
}

double detail_energy_percent(const WaveletDecomposition& decomposition, int level) {
  const double band = sum_of_squares(decomposition.detail(level));
  const double total = total_energy(decomposition);
  return total == 0.0 ? 0.0 : 100.0 * band / total;
}

}  // namespace bcisim::dsp
