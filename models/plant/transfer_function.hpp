#pragma once
// Rational transfer function N(s)/D(s) with real coefficients (Polynomial: ascending powers, see
// polynomial.hpp). Algebra does not cancel common factors: series/feedback return the textbook
// products, which is what the root locus of 1 + K G1 G2 needs (Section IV, Fig. 4).
#include <complex>
#include <vector>

#include "models/plant/polynomial.hpp"

namespace bcisim::plant {

class TransferFunction {
 public:
  TransferFunction();   // the unit gain 1/1
  // Both polynomials are trimmed. A zero denominator is a precondition violation (checked by
  // is_valid(), not thrown: analysis code reports it).
  TransferFunction(Polynomial numerator, Polynomial denominator);
  static TransferFunction gain(double k);

  const Polynomial& numerator() const { return numerator_; }
  const Polynomial& denominator() const { return denominator_; }
  bool is_valid() const { return !is_zero(denominator_); }
  bool is_proper() const { return degree(numerator_) <= degree(denominator_); }
  bool is_strictly_proper() const { return degree(numerator_) < degree(denominator_); }

  std::complex<double> evaluate(std::complex<double> s) const;
  // Value at s = 0 (N(0)/D(0)); infinite for a pole at the origin.
  double dc_gain() const;

  std::vector<std::complex<double>> poles() const { return roots(denominator_); }
  std::vector<std::complex<double>> zeros() const { return roots(numerator_); }

  // Divides numerator and denominator by the denominator's highest coefficient (monic D).
  TransferFunction normalized() const;

 private:
  Polynomial numerator_;
  Polynomial denominator_;
};

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b);   // series
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b);   // parallel
TransferFunction operator*(double k, const TransferFunction& g);

TransferFunction series(const TransferFunction& g1, const TransferFunction& g2);     // G1 G2
TransferFunction parallel(const TransferFunction& g1, const TransferFunction& g2);   // G1 + G2
// Negative feedback G / (1 + G H) = (Gn Hd) / (Gd Hd + Gn Hn).
TransferFunction feedback(const TransferFunction& g, const TransferFunction& h);
// Unity negative feedback G / (1 + G) = Gn / (Gd + Gn).
TransferFunction feedback(const TransferFunction& g);

}  // namespace bcisim::plant
