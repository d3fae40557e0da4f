#include "models/dsp/elliptic_functions.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace bcisim::dsp {
namespace {

TEST(EllipticFunctions, CompleteIntegralKnownValues) {
  EXPECT_DOUBLE_EQ(ellipk(0.0), std::numbers::pi / 2.0);
  // K(1/2) = Gamma(1/4)^2 / (4 sqrt(pi)) (A&S 17.3.?), 1.8540746773013719...
  EXPECT_NEAR(ellipk(0.5), 1.8540746773013719, 1e-15);
  EXPECT_NEAR(ellipk(0.9), 2.5780921133481733, 1e-14);
  // The complement form agrees with the direct one where both are accurate.
  EXPECT_NEAR(ellipk_complement(0.1), ellipk(0.9), 1e-14);
  // K(1 - m1) ~ ln(4 / sqrt(m1)) for tiny m1 (A&S 17.3.26).
  EXPECT_NEAR(ellipk_complement(1e-12), std::log(4.0 / 1e-6), 1e-9);
}

TEST(EllipticFunctions, JacobiIdentities) {
  for (double m : {1e-6, 0.1, 0.5, 0.9, 0.999}) {
    const double capk = ellipk(m);
    for (double u : {0.0, 0.3, 1.0, capk / 3.0, capk, 2.7}) {
      const JacobiElliptic e = ellipj(u, m);
      EXPECT_NEAR(e.sn * e.sn + e.cn * e.cn, 1.0, 1e-14);
      EXPECT_NEAR(e.dn * e.dn + m * e.sn * e.sn, 1.0, 1e-14);
    }
    EXPECT_NEAR(ellipj(capk, m).sn, 1.0, 1e-13);  // sn(K) = 1
  }
  EXPECT_DOUBLE_EQ(ellipj(0.7, 0.0).sn, std::sin(0.7));
  EXPECT_NEAR(ellipj(0.7, 1.0).sn, std::tanh(0.7), 2e-16);
}

TEST(EllipticFunctions, InverseSnInvertsSn) {
  for (double m : {1e-7, 0.2, 0.8}) {
    for (double u : {0.1, 0.5, 1.2}) {
      const JacobiElliptic e = ellipj(u, m);
      const auto back = inverse_sn(e.sn, m);
      EXPECT_NEAR(back.real(), u, 1e-12) << "m " << m;
      EXPECT_NEAR(back.imag(), 0.0, 1e-12);
    }
  }
  // sc(r, 1 - m) = -j sn(j r, m): imaginary arguments give purely imaginary results.
  const auto jr = inverse_sn({0.0, 2.0}, 0.3);
  EXPECT_NEAR(jr.real(), 0.0, 1e-14);
  const JacobiElliptic e = ellipj(jr.imag(), 0.7);
  EXPECT_NEAR(e.sn / e.cn, 2.0, 1e-12);
}

TEST(EllipticFunctions, DegreeEquationHolds) {
  // N K'(m)/K(m) = K'(m1)/K(m1).
  for (int n : {2, 3, 5}) {
    for (double m1 : {1e-7, 1e-3, 0.05}) {
      const double m = elliptic_degree(n, m1);
      const double lhs = n * ellipk_complement(m) / ellipk(m);
      const double rhs = ellipk_complement(m1) / ellipk(m1);
      EXPECT_NEAR(lhs, rhs, 1e-12 * rhs) << "n " << n << " m1 " << m1;
    }
  }
}

}  // namespace
}  // namespace bcisim::dsp
