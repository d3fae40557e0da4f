#include "models/plant/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/plant/routh_hurwitz.hpp"

namespace bcisim::plant {

Polynomial closed_loop_characteristic(const TransferFunction& open_loop, double gain) {
  return add(open_loop.denominator(), scale(open_loop.numerator(), gain));
}

std::vector<std::complex<double>> closed_loop_poles(const TransferFunction& open_loop,
                                                    double gain) {
  return roots(closed_loop_characteristic(open_loop, gain));
}

double max_real_part(const std::vector<std::complex<double>>& poles) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& p : poles) m = std::max(m, p.real());
  return m;
}

bool closed_loop_stable(const TransferFunction& open_loop, double gain) {
  const auto poles = closed_loop_poles(open_loop, gain);
  for (const auto& p : poles) {
    if (!std::isfinite(p.real()) || !std::isfinite(p.imag())) return false;
  }
  return max_real_part(poles) < 0.0;
}

namespace {

// Reorders `next` so next[b] is the pole nearest to previous[b]: repeatedly take the globally
// closest (previous, next) pair among the unassigned ones.
std::vector<std::complex<double>> match_branches(const std::vector<std::complex<double>>& previous,
                                                 const std::vector<std::complex<double>>& next) {
  if (previous.size() != next.size()) return next;
  const std::size_t n = next.size();
  std::vector<std::complex<double>> out(n);
  std::vector<bool> used_prev(n, false);
  std::vector<bool> used_next(n, false);
  for (std::size_t round = 0; round < n; ++round) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0;
    std::size_t bj = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (used_prev[i]) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (used_next[j]) continue;
        const double d = std::abs(previous[i] - next[j]);
        if (d < best) { best = d; bi = i; bj = j; }
      }
    }
    used_prev[bi] = true;
    used_next[bj] = true;
    out[bi] = next[bj];
  }
  return out;
}

// Deterministic order for the first gain: by real part, then imaginary part.
std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

}  // namespace

std::vector<RootLocusPoint> root_locus(const TransferFunction& open_loop,
                                       const std::vector<double>& gains) {
  std::vector<RootLocusPoint> out;
  out.reserve(gains.size());
  for (double k : gains) {
    auto poles = closed_loop_poles(open_loop, k);
    poles = out.empty() ? sorted(std::move(poles)) : match_branches(out.back().poles, poles);
    out.push_back(RootLocusPoint{k, std::move(poles)});
  }
  return out;
}

std::vector<double> linear_gains(double k_min, double k_max, int count) {
  std::vector<double> g;
  if (count < 2) return {k_min};
  g.reserve(static_cast<std::size_t>(count));
  // Computed from the index, not accumulated, so the last gain is exactly k_max.
  for (int i = 0; i < count; ++i) {
    g.push_back(i == count - 1 ? k_max
                               : k_min + (k_max - k_min) * static_cast<double>(i) /
                                             static_cast<double>(count - 1));
  }
  return g;
}

StabilityMargin stability_margin_gain(const TransferFunction& open_loop, double k_max,
                                      double tolerance) {
  StabilityMargin m;
  if (!open_loop.is_valid()) {
    m.error = "open loop has a zero denominator";
    return m;
  }
  if (!(k_max > 0.0) || !std::isfinite(k_max) || !(tolerance > 0.0)) {
    m.error = "k_max and tolerance must be finite and > 0";
    return m;
  }
  // Tiny K: a pole leaves the open-loop pole at the origin at Re s ~ -K·N(0)/D'(0); Routh-Hurwitz
  // judges that more robustly than the sign of a tiny computed eigenvalue, so accept either.
  double lo = 1e-6 * k_max;
  double hi = k_max;
  if (!closed_loop_stable(open_loop, lo) &&
      !routh_hurwitz_stable(closed_loop_characteristic(open_loop, lo))) {
    m.error = "closed loop is unstable already at K = 0+ (no stable gain interval from 0)";
    return m;
  }
  if (closed_loop_stable(open_loop, hi)) {
    m.error = "closed loop is stable up to k_max; increase k_max";
    m.gain = k_max;
    return m;
  }
  while (hi - lo > tolerance) {
    const double mid = 0.5 * (lo + hi);
    if (closed_loop_stable(open_loop, mid)) lo = mid; else hi = mid;
    ++m.bisection_iterations;
  }
  m.gain = 0.5 * (lo + hi);
  m.routh_stable_below =
      routh_hurwitz_stable(closed_loop_characteristic(open_loop, m.gain * (1.0 - 1e-6)));
  m.routh_stable_above =
      routh_hurwitz_stable(closed_loop_characteristic(open_loop, m.gain * (1.0 + 1e-6)));
  m.poles_at_margin = closed_loop_poles(open_loop, m.gain);
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& p : m.poles_at_margin) {
    if (std::abs(p.real()) < closest) {
      closest = std::abs(p.real());
      m.crossing_frequency_rad_s = std::abs(p.imag());
    }
  }
  if (!m.routh_stable_below || m.routh_stable_above) {
    m.error = std::string("Routh-Hurwitz disagrees with the eigenvalue bisection at K* = ") +
              std::to_string(m.gain) + ": stable below " +
              (m.routh_stable_below ? "yes" : "no") + ", stable above " +
              (m.routh_stable_above ? "yes" : "no");
    return m;
  }
  m.ok = true;
  return m;
}

}  // namespace bcisim::plant
