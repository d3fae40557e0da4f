#include "models/dsp/zpk_to_sos.hpp"

#include <algorithm>
#include <complex>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace bcisim::dsp {
namespace {

using Complex = std::complex<double>;
using Roots = std::vector<Complex>;

constexpr double kConjugateTol = 100.0 * std::numeric_limits<double>::epsilon();

// scipy's np.isreal: the imaginary part is exactly zero (after _cplxreal made it so).
bool is_real(Complex c) { return c.imag() == 0.0; }

// One representative (positive imaginary part, averaged with its partner) per conjugate pair,
// sorted by real part (ties by |imag|), followed by the real roots in increasing order.
Roots conjugate_pairs_then_reals(Roots z) {
  std::stable_sort(z.begin(), z.end(), [](Complex a, Complex b) {
    if (a.real() != b.real()) return a.real() < b.real();
    return std::abs(a.imag()) < std::abs(b.imag());
  });
  Roots reals;
  Roots positive;
  Roots negative;
  for (const auto& c : z) {
    if (std::abs(c.imag()) <= kConjugateTol * std::abs(c)) {
      reals.push_back(c.real());
    } else if (c.imag() > 0.0) {
      positive.push_back(c);
    } else {
      negative.push_back(c);
    }
  }
  if (positive.size() != negative.size()) {
    throw std::invalid_argument("zpk_to_sos: complex root without its conjugate");
  }
  // Runs of (nearly) equal real part are re-sorted by |imag| so partners line up.
  const auto by_abs_imag = [](Complex a, Complex b) { return std::abs(a.imag()) < std::abs(b.imag()); };
  std::size_t start = 0;
  while (start < positive.size()) {
    std::size_t stop = start + 1;
    while (stop < positive.size() &&
           positive[stop].real() - positive[stop - 1].real() <=
               kConjugateTol * std::abs(positive[stop - 1])) {
      ++stop;
    }
    if (stop - start > 1) {
      std::stable_sort(positive.begin() + start, positive.begin() + stop, by_abs_imag);
      std::stable_sort(negative.begin() + start, negative.begin() + stop, by_abs_imag);
    }
    start = stop;
  }
  Roots out;
  for (std::size_t i = 0; i < positive.size(); ++i) {
    if (std::abs(positive[i] - std::conj(negative[i])) > kConjugateTol * std::abs(negative[i])) {
      throw std::invalid_argument("zpk_to_sos: complex root without its conjugate");
    }
    out.push_back((positive[i] + std::conj(negative[i])) / 2.0);
  }
  out.insert(out.end(), reals.begin(), reals.end());
  return out;
}

// Index of the root closest to the unit circle (first on ties, as numpy.argmin).
std::size_t index_worst(const Roots& p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (std::abs(1.0 - std::abs(p[i])) < std::abs(1.0 - std::abs(p[best]))) best = i;
  }
  return best;
}

enum class Kind { kAny, kReal, kComplex };

// Nearest root of the requested kind to `to` (scipy's _nearest_real_complex_idx).
std::size_t index_nearest(const Roots& from, Complex to, Kind kind) {
  std::size_t best = from.size();
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (kind == Kind::kReal && !is_real(from[i])) continue;
    if (kind == Kind::kComplex && is_real(from[i])) continue;
    if (best == from.size() || std::abs(from[i] - to) < std::abs(from[best] - to)) best = i;
  }
  if (best == from.size()) throw std::logic_error("zpk_to_sos: no root of the requested kind");
  return best;
}

Complex take(Roots& r, std::size_t i) {
  const Complex c = r[i];
  r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
  return c;
}

std::size_t count_real(const Roots& r) {
  return static_cast<std::size_t>(std::count_if(r.begin(), r.end(), is_real));
}

// Monic polynomial with the given roots, descending powers (numpy.poly), real part kept.
std::vector<double> poly(const Roots& roots) {
  std::vector<Complex> c{1.0};
  for (const auto& r : roots) {
    std::vector<Complex> next(c.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.size(); ++i) {
      next[i] += c[i];
      next[i + 1] += -r * c[i];
    }
    c = std::move(next);
  }
  std::vector<double> out;
  for (const auto& x : c) out.push_back(x.real());
  return out;
}

// A section from up to two zeros and two poles; shorter polynomials are right-aligned
// (scipy's _single_zpksos), i.e. missing roots sit at the origin.
Eigen::Matrix<double, 1, 6> single_section(const Roots& zeros, const Roots& poles) {
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
  const auto b = poly(zeros);
  const auto a = poly(poles);
  for (std::size_t i = 0; i < b.size(); ++i) row(static_cast<Eigen::Index>(3 - b.size() + i)) = b[i];
  for (std::size_t i = 0; i < a.size(); ++i) row(static_cast<Eigen::Index>(6 - a.size() + i)) = a[i];
  return row;
}

}  // namespace

Sos zpk_to_sos(const Zpk& digital) {
  Roots z = digital.zeros;
  Roots p = digital.poles;
  if (z.empty() && p.empty()) {
    Sos sos(1, 6);
    sos << digital.gain, 0.0, 0.0, 1.0, 0.0, 0.0;
    return sos;
  }
  while (p.size() < z.size()) p.push_back(0.0);
  while (z.size() < p.size()) z.push_back(0.0);
  const std::size_t n_sections = (p.size() + 1) / 2;
  if (p.size() % 2 == 1) {
    p.push_back(0.0);
    z.push_back(0.0);
  }
  z = conjugate_pairs_then_reals(z);
  p = conjugate_pairs_then_reals(p);

  Sos sos = Sos::Zero(static_cast<Eigen::Index>(n_sections), 6);
  for (std::size_t si = n_sections; si-- > 0;) {
    const auto row = static_cast<Eigen::Index>(si);
    const Complex p1 = take(p, index_worst(p));
    if (is_real(p1) && count_real(p) == 0) {
      // Last real pole: pair it with the nearest real zero, padding with the origin.
      const Complex z1 = take(z, index_nearest(z, p1, Kind::kReal));
      sos.row(row) = single_section({z1, 0.0}, {p1, 0.0});
    } else if (p.size() + 1 == z.size() && !is_real(p1) && count_real(p) == 1 &&
               count_real(z) == 1) {
      // One real pole and one real zero remain: this complex pole must take a complex zero.
      const Complex z1 = take(z, index_nearest(z, p1, Kind::kComplex));
      sos.row(row) = single_section({z1, std::conj(z1)}, {p1, std::conj(p1)});
    } else {
      Complex p2;
      if (is_real(p1)) {
        // Second real pole: the remaining real one closest to the unit circle.
        std::vector<std::size_t> real_idx;
        Roots real_p;
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (is_real(p[i])) {
            real_idx.push_back(i);
            real_p.push_back(p[i]);
          }
        }
        p2 = take(p, real_idx[index_worst(real_p)]);
      } else {
        p2 = std::conj(p1);
      }
      if (!z.empty()) {
        const Complex z1 = take(z, index_nearest(z, p1, Kind::kAny));
        if (!is_real(z1)) {
          sos.row(row) = single_section({z1, std::conj(z1)}, {p1, p2});
        } else if (!z.empty()) {
          const Complex z2 = take(z, index_nearest(z, p1, Kind::kReal));
          sos.row(row) = single_section({z1, z2}, {p1, p2});
        } else {
          sos.row(row) = single_section({z1}, {p1, p2});
        }
      } else {
        sos.row(row) = single_section({}, {p1, p2});
      }
    }
  }
  sos.row(0).head<3>() *= digital.gain;
  return sos;
}

}  // namespace bcisim::dsp
