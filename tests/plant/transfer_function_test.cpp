// Polynomial and transfer-function algebra on hand-checkable cases, and the paper's G1/G2.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>

#include "models/plant/paper_transfer_functions.hpp"
#include "models/plant/polynomial.hpp"
#include "models/plant/transfer_function.hpp"

namespace bcisim::plant {
namespace {

void expect_poly(const Polynomial& p, std::initializer_list<double> ascending, double tol = 1e-12) {
  ASSERT_EQ(p.size(), static_cast<Eigen::Index>(ascending.size())) << p.transpose();
  Eigen::Index i = 0;
  for (double c : ascending) {
    EXPECT_NEAR(p[i], c, tol * std::max(1.0, std::abs(c))) << "coefficient of s^" << i;
    ++i;
  }
}

std::vector<std::complex<double>> sorted(std::vector<std::complex<double>> v) {
  std::sort(v.begin(), v.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

TEST(Polynomial, OrderingTrimAndArithmetic) {
  const Polynomial p = make_polynomial({1.0, 2.0, 0.0, 0.0});   // 1 + 2 s, trailing zeros trimmed
  expect_poly(p, {1.0, 2.0});
  EXPECT_EQ(degree(p), 1);
  expect_poly(polynomial_from_descending({3.0, 2.0, 1.0}), {1.0, 2.0, 3.0});
  // (s + 1)(s - 1) = s² - 1
  expect_poly(multiply(make_polynomial({1, 1}), make_polynomial({-1, 1})), {-1, 0, 1});
  // (s² + 1) + (-s² + s) = s + 1: the leading coefficient cancels and is trimmed.
  expect_poly(add(make_polynomial({1, 0, 1}), make_polynomial({0, 1, -1})), {1, 1});
  EXPECT_TRUE(is_zero(add(make_polynomial({1, 2}), make_polynomial({-1, -2}))));
  EXPECT_EQ(evaluate(make_polynomial({1, 2, 3}), 2.0), 17.0);
  const std::complex<double> j(0.0, 1.0);
  EXPECT_EQ(evaluate(make_polynomial({1, 0, 1}), j), std::complex<double>(0.0, 0.0));
  expect_poly(trim(make_polynomial({1.0, 1e-20}), 1e-15), {1.0});
}

TEST(Polynomial, RootsFromCompanionMatrix) {
  // (s + 1)(s + 2)(s² + 2 s + 5) -> -1, -2, -1 ± 2j
  const Polynomial p = multiply(multiply(make_polynomial({1, 1}), make_polynomial({2, 1})),
                                make_polynomial({5, 2, 1}));
  const auto r = sorted(roots(p));
  ASSERT_EQ(r.size(), 4u);
  // Sorted by real part then imaginary part: -2, -1-2j, -1, -1+2j.
  EXPECT_NEAR(r[0].real(), -2.0, 1e-12);
  EXPECT_NEAR(r[0].imag(), 0.0, 1e-12);
  int pair = 0;
  int real_one = 0;
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_NEAR(r[i].real(), -1.0, 1e-12);
    if (std::abs(std::abs(r[i].imag()) - 2.0) < 1e-12) ++pair;
    if (std::abs(r[i].imag()) < 1e-12) ++real_one;
  }
  EXPECT_EQ(pair, 2);
  EXPECT_EQ(real_one, 1);
  // Exact zero roots split off: s² (s + 3)
  const auto z = sorted(roots(make_polynomial({0, 0, 3, 1})));
  ASSERT_EQ(z.size(), 3u);
  EXPECT_EQ(z[0], std::complex<double>(-3.0, 0.0));
  EXPECT_EQ(z[1], std::complex<double>(0.0, 0.0));
  EXPECT_EQ(z[2], std::complex<double>(0.0, 0.0));
  EXPECT_TRUE(roots(make_polynomial({4.0})).empty());
  // Badly scaled, like eq. (18): 1.24e-5 s² + 7.46e-4 s + 3.72e-3, roots from the quadratic formula.
  const double a = 1.24e-5, b = 7.46e-4, c = 3.72e-3;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const auto q = sorted(roots(make_polynomial({c, b, a})));
  EXPECT_NEAR(q[0].real(), (-b - disc) / (2 * a), 1e-12 * 60);
  EXPECT_NEAR(q[1].real(), 2 * c / (-b - disc), 1e-12 * 5);
}

TEST(TransferFunction, SeriesParallelFeedback) {
  const TransferFunction g1(make_polynomial({1}), make_polynomial({1, 1}));   // 1/(s+1)
  const TransferFunction g2(make_polynomial({2}), make_polynomial({3, 1}));   // 2/(s+3)
  const TransferFunction s = series(g1, g2);                                  // 2/(s²+4s+3)
  expect_poly(s.numerator(), {2});
  expect_poly(s.denominator(), {3, 4, 1});
  const TransferFunction p = g1 + g2;   // (s + 3 + 2 s + 2)/((s+1)(s+3)) = (3 s + 5)/(s²+4s+3)
  expect_poly(p.numerator(), {5, 3});
  expect_poly(p.denominator(), {3, 4, 1});
  // Unity feedback of 1/(s(s+1)): 1/(s² + s + 1)
  const TransferFunction l(make_polynomial({1}), make_polynomial({0, 1, 1}));
  const TransferFunction cl = feedback(l);
  expect_poly(cl.numerator(), {1});
  expect_poly(cl.denominator(), {1, 1, 1});
  // feedback with H = 2/(s+3): G/(1+GH) = (s+3)/((s+1)(s+3) + 2) = (s+3)/(s²+4s+5)
  const TransferFunction f = feedback(g1, g2);
  expect_poly(f.numerator(), {3, 1});
  expect_poly(f.denominator(), {5, 4, 1});
  // feedback(G, 1) equals feedback(G).
  const TransferFunction f1 = feedback(l, TransferFunction{});
  expect_poly(f1.denominator(), {1, 1, 1});
  // evaluate: cl(j) = 1/(1 + j - 1) = -j
  const auto v = cl.evaluate({0.0, 1.0});
  EXPECT_NEAR(v.real(), 0.0, 1e-15);
  EXPECT_NEAR(v.imag(), -1.0, 1e-15);
  EXPECT_DOUBLE_EQ(cl.dc_gain(), 1.0);
  const TransferFunction k = 3.0 * g1;
  expect_poly(k.numerator(), {3});
  EXPECT_TRUE(cl.is_strictly_proper());
  EXPECT_FALSE(TransferFunction(make_polynomial({1}), make_polynomial({0})).is_valid());
}

TEST(PaperTransferFunctions, MotorG2Eq18) {
  const TransferFunction g2 = dc_motor_transfer_function(DcMotorParams{});
  // REFERENCE.md: 0.06 / (1.24e-5 s³ + 7.46e-4 s² + 3.72e-3 s)
  expect_poly(g2.numerator(), {0.06});
  expect_poly(g2.denominator(), {0.0, 3.72e-3, 7.46e-4, 1.24e-5}, 1e-14);
  const TransferFunction n = TransferFunction(g2.numerator() / 3.72e-3, g2.denominator() / 3.72e-3);
  EXPECT_NEAR(n.numerator()[0], 16.13, 0.005);   // 16.129 rad/s per V (eq. 20)
  const TransferFunction r = rounded_eq20_motor_transfer_function();
  expect_poly(r.denominator(), {0.0, 1.0, 0.201, 0.0033});
  // Poles of G2: 0 and the two real electromechanical poles.
  const auto p = sorted(g2.poles());
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[2], std::complex<double>(0.0, 0.0));
  EXPECT_NEAR(p[0].real() * p[1].real(), 3.72e-3 / 1.24e-5, 1e-9 * 300);
  EXPECT_NEAR(p[0].real() + p[1].real(), -7.46e-4 / 1.24e-5, 1e-9 * 60);
}

TEST(PaperTransferFunctions, ControllerG1Eq17And19) {
  // ΔT = 1 s, λ = 0.5: K (s + 0.5)/(s + 1), eq. (19).
  const TransferFunction g1 = p300_controller_transfer_function(2.0, 0.5, 1.0);
  expect_poly(g1.numerator(), {1.0, 2.0});
  expect_poly(g1.denominator(), {1.0, 1.0});
  // ΔT = 2 s, λ = 0.1, v0 = 1: 2 (s + 0.1) / (s + 0.1 + 0.25)
  const TransferFunction h = p300_controller_transfer_function(1.0, 0.1, 2.0);
  expect_poly(h.numerator(), {0.2, 2.0});
  expect_poly(h.denominator(), {0.35, 1.0});
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  EXPECT_EQ(degree(ol.denominator()), 4);
  EXPECT_EQ(degree(ol.numerator()), 1);
}

}  // namespace
}  // namespace bcisim::plant
