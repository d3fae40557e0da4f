#include "models/dsp/fft.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

namespace bcisim::dsp {
namespace {

using Complex = std::complex<double>;

// Plain complex product. std::complex operator* follows C99 Annex G (NaN/inf recovery) and GCC
// compiles it to a __muldc3 call unless -fcx-limited-range; the FFT's operands are finite, so the
// textbook formula gives the same finite results at a fraction of the cost.
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

bool is_power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

std::size_t next_power_of_two(std::size_t n) {
  std::size_t m = 1;
  while (m < n) m <<= 1;
  return m;
}

// Forward twiddles e^{-j 2 pi k / n}, k < n/2, computed directly from their angles (no
// recurrence) to keep the error at a few ulps; the backward transform uses their conjugates.
std::vector<Complex> twiddles(std::size_t n) {
  std::vector<Complex> w(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    w[k] = std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n));
  }
  return w;
}

// In-place radix-2 decimation in time; sign -1 forward, +1 backward (unscaled).
void radix2(std::vector<Complex>& a, const std::vector<Complex>& twiddle, int sign) {
  const std::size_t n = a.size();
  if (n <= 1) return;
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  // Butterflies on the interleaved doubles ([complex.numbers]/4 guarantees the layout): with
  // std::complex temporaries GCC spills halves through the stack (store-forwarding stalls).
  double* d = reinterpret_cast<double*>(a.data());
  const double* t = reinterpret_cast<const double*>(twiddle.data());
  const double conj_sign = sign < 0 ? 1.0 : -1.0;
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2;
    const std::size_t stride = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < half; ++k) {
        const double wr = t[2 * k * stride];
        const double wi = conj_sign * t[2 * k * stride + 1];
        double* u = d + 2 * (start + k);
        double* v = d + 2 * (start + k + half);
        const double vr = v[0] * wr - v[1] * wi;
        const double vi = v[0] * wi + v[1] * wr;
        v[0] = u[0] - vr;
        v[1] = u[1] - vi;
        u[0] = u[0] + vr;
        u[1] = u[1] + vi;
      }
    }
  }
}

// Bluestein: X(k) = w(k) sum_n [x(n) w(n)] conj(w(k - n)), w(n) = e^{sign j pi n^2 / N}.
std::vector<Complex> bluestein(const std::vector<Complex>& x, int sign) {
  const std::size_t n = x.size();
  const std::size_t m = next_power_of_two(2 * n - 1);
  std::vector<Complex> w(n);
  for (std::size_t k = 0; k < n; ++k) {
    // n^2 mod 2N keeps the chirp angle small and exact for long transforms.
    const std::uint64_t k2 = (static_cast<std::uint64_t>(k) * k) % (2 * n);
    w[k] = std::polar(1.0, sign * std::numbers::pi * static_cast<double>(k2) / static_cast<double>(n));
  }
  const std::vector<Complex> tw = twiddles(m);
  std::vector<Complex> a(m, 0.0);
  std::vector<Complex> b(m, 0.0);
  for (std::size_t k = 0; k < n; ++k) a[k] = mul(x[k], w[k]);
  b[0] = std::conj(w[0]);
  for (std::size_t k = 1; k < n; ++k) b[k] = b[m - k] = std::conj(w[k]);
  radix2(a, tw, -1);
  radix2(b, tw, -1);
  for (std::size_t k = 0; k < m; ++k) a[k] = mul(a[k], b[k]);
  radix2(a, tw, +1);
  std::vector<Complex> out(n);
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) out[k] = mul(w[k], a[k]) * scale;
  return out;
}

std::vector<Complex> transform(const std::vector<Complex>& x, int sign) {
  if (x.size() <= 1) return x;
  if (is_power_of_two(x.size())) {
    std::vector<Complex> a = x;
    radix2(a, twiddles(a.size()), sign);
    return a;
  }
  return bluestein(x, sign);
}

}  // namespace

std::vector<std::complex<double>> fft(const std::vector<std::complex<double>>& x) {
  return transform(x, -1);
}

std::vector<std::complex<double>> ifft(const std::vector<std::complex<double>>& x) {
  std::vector<Complex> out = transform(x, +1);
  const double scale = 1.0 / static_cast<double>(x.size());
  for (auto& c : out) c *= scale;
  return out;
}

}  // namespace bcisim::dsp
