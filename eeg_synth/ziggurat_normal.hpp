#pragma once
// Standard normal draws by the ziggurat method (Marsaglia and Tsang 2000, J. Stat. Softw. 5(8)),
// on top of a kernel RandomStream's 64-bit outputs. The generator draws about forty normals per
// sample (background dipoles, rhythm drivers, sensor noise); the polar method's logarithm and
// square root made them more than half of the cost, while the ziggurat needs one 64-bit draw and
// a table look-up in about 99 % of the cases. Written here, not taken from a library, for the
// same reason as the kernel's draws: std::normal_distribution is implementation-defined.
//
// 128 layers of equal area v under f(x) = exp(-x^2/2) (unnormalised), r = 3.442619855899 the
// start of the tail. One 64-bit word gives the layer (7 bits), the sign (1 bit) and a 53-bit
// uniform; the tail is sampled by Marsaglia's exponential rejection.
#include <array>
#include <cmath>
#include <cstdint>

#include "engine/kernel/random.hpp"

namespace bcisim::eeg {

class ZigguratNormal {
 public:
  static constexpr int kLayers = 128;
  static constexpr double kTail = 3.442619855899;
  static constexpr double kArea = 9.91256303526217e-3;

  static double draw(kernel::RandomStream& rng) {
    const Tables& t = tables();
    for (;;) {
      const std::uint64_t u = rng.next_u64();
      const int i = static_cast<int>(u & 0x7f);
      const bool negative = (u & 0x80) != 0;
      const double uf = static_cast<double>(u >> 11) * 0x1.0p-53;
      const double x = uf * t.x[static_cast<std::size_t>(i)];
      if (x < t.x[static_cast<std::size_t>(i) + 1]) return negative ? -x : x;  // inside the layer's core
      if (i == 0) {
        // Tail beyond r: x = r + a with a ~ Exp(r), accepted with probability exp(-a^2/2).
        for (;;) {
          const double a = -std::log(1.0 - rng.uniform01()) / kTail;
          const double b = -std::log(1.0 - rng.uniform01());
          if (b + b > a * a) return negative ? -(kTail + a) : kTail + a;
        }
      }
      // Wedge between x[i+1] and x[i]: accept under the curve.
      const double y = t.f[static_cast<std::size_t>(i)] +
                       rng.uniform01() * (t.f[static_cast<std::size_t>(i) + 1] - t.f[static_cast<std::size_t>(i)]);
      if (y < std::exp(-0.5 * x * x)) return negative ? -x : x;
    }
  }

 private:
  struct Tables {
    std::array<double, kLayers + 1> x{};  // layer widths, decreasing; x[0] = v / f(r), x[1] = r, x[128] = 0
    std::array<double, kLayers + 1> f{};  // f(x[i])
  };
  static const Tables& tables() {
    static const Tables kTables = [] {
      Tables t;
      const double fr = std::exp(-0.5 * kTail * kTail);
      t.x[0] = kArea / fr;
      t.x[1] = kTail;
      for (int i = 1; i < kLayers - 1; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        t.x[ii + 1] = std::sqrt(-2.0 * std::log(kArea / t.x[ii] + std::exp(-0.5 * t.x[ii] * t.x[ii])));
      }
      t.x[kLayers] = 0.0;
      for (std::size_t i = 0; i <= static_cast<std::size_t>(kLayers); ++i) t.f[i] = std::exp(-0.5 * t.x[i] * t.x[i]);
      t.f[0] = fr;  // the base strip's wedge is never used (its outside part is the tail)
      return t;
    }();
    return kTables;
  }
};

}  // namespace bcisim::eeg
