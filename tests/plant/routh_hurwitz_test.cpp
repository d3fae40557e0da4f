// Routh–Hurwitz against companion-matrix eigenvalues on random polynomials, and known cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "models/plant/polynomial.hpp"
#include "models/plant/root_locus.hpp"
#include "models/plant/routh_hurwitz.hpp"

namespace bcisim::plant {
namespace {

// Fixed 64-bit LCG (Knuth MMIX constants): deterministic, no std:: distributions.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);   // [0,1)
    return lo + (hi - lo) * u;
  }

 private:
  std::uint64_t state_;
};

TEST(RouthHurwitz, KnownCases) {
  EXPECT_TRUE(routh_hurwitz_stable(make_polynomial({1, 1})));           // s + 1
  EXPECT_FALSE(routh_hurwitz_stable(make_polynomial({-1, 1})));         // s - 1
  EXPECT_TRUE(routh_hurwitz_stable(make_polynomial({6, 11, 6, 1})));    // (s+1)(s+2)(s+3)
  EXPECT_TRUE(routh_hurwitz_stable(make_polynomial({-6, -11, -6, -1})));   // same roots
  // s³ + s² + 2 s + 8: first column 1, 1, -6, 8 -> two sign changes, two RHP roots.
  const RouthHurwitzResult r = routh_hurwitz(make_polynomial({8, 2, 1, 1}));
  EXPECT_FALSE(r.stable);
  EXPECT_FALSE(r.degenerate);
  EXPECT_EQ(r.sign_changes, 2);
  EXPECT_DOUBLE_EQ(r.array(2, 0), -6.0);
  EXPECT_DOUBLE_EQ(r.array(3, 0), 8.0);
  // s³ + 2 s² + 3 s + 4: array rows [1 3] [2 4] [1 0] [4 0]
  const RouthHurwitzResult a = routh_hurwitz(make_polynomial({4, 3, 2, 1}));
  EXPECT_TRUE(a.stable);
  EXPECT_DOUBLE_EQ(a.array(0, 1), 3.0);
  EXPECT_DOUBLE_EQ(a.array(1, 1), 4.0);
  EXPECT_DOUBLE_EQ(a.array(2, 0), 1.0);
  EXPECT_DOUBLE_EQ(a.array(3, 0), 4.0);
}

TEST(RouthHurwitz, ZeroFirstElementIsReportedAndNotStable) {
  // s⁴ + s³ + 2 s² + 2 s + 3: row 2 first entry is 2 - 2 = 0 (classic ε case; two RHP roots).
  const RouthHurwitzResult r = routh_hurwitz(make_polynomial({3, 2, 2, 1, 1}));
  EXPECT_TRUE(r.degenerate);
  EXPECT_EQ(r.degenerate_row, 2);
  EXPECT_FALSE(r.stable);
  // Imaginary-axis pair: (s² + 1)(s + 1) = s³ + s² + s + 1 -> zero row.
  const RouthHurwitzResult m = routh_hurwitz(make_polynomial({1, 1, 1, 1}));
  EXPECT_TRUE(m.degenerate);
  EXPECT_FALSE(m.stable);
  // A root at the origin (G2's integrator at K = 0).
  EXPECT_FALSE(routh_hurwitz_stable(make_polynomial({0, 1, 1})));
  // Missing middle coefficient: s² + 1.
  EXPECT_FALSE(routh_hurwitz_stable(make_polynomial({1, 0, 1})));
}

TEST(RouthHurwitz, AgreesWithEigenvaluesOnRandomPolynomials) {
  Lcg rng(20200101);
  int stable_count = 0;
  int unstable_count = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform(0.0, 7.0));   // degree 1..7
    Polynomial p = make_polynomial({1.0});
    double max_re = -1e300;
    int placed = 0;
    while (placed < n) {
      const double re = rng.uniform(-3.0, 0.6);
      if (n - placed >= 2 && rng.uniform(0.0, 1.0) < 0.5) {
        const double im = rng.uniform(0.1, 3.0);
        p = multiply(p, make_polynomial({re * re + im * im, -2.0 * re, 1.0}));   // conjugate pair
        placed += 2;
      } else {
        p = multiply(p, make_polynomial({-re, 1.0}));
        placed += 1;
      }
      max_re = std::max(max_re, re);
    }
    p = scale(p, rng.uniform(0.1, 10.0));
    if (std::abs(max_re) < 1e-2) continue;   // too close to the axis to be a fair comparison
    const bool by_eigen = max_real_part(roots(p)) < 0.0;
    const RouthHurwitzResult r = routh_hurwitz(p);
    ASSERT_EQ(r.stable, by_eigen) << "trial " << trial << " p = " << p.transpose();
    ASSERT_EQ(r.stable, max_re < 0.0);
    if (!r.degenerate && !r.stable) {
      // Sign changes count the right-half-plane roots.
      int rhp = 0;
      for (const auto& z : roots(p)) rhp += z.real() > 0.0 ? 1 : 0;
      EXPECT_EQ(r.sign_changes, rhp) << "trial " << trial;
    }
    (r.stable ? stable_count : unstable_count) += 1;
  }
  EXPECT_GT(stable_count, 200);
  EXPECT_GT(unstable_count, 200);
}

}  // namespace
}  // namespace bcisim::plant
