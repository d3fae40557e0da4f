#include "models/plant/transfer_function.hpp"

#include <limits>
#include <utility>

namespace bcisim::plant {

TransferFunction::TransferFunction()
    : numerator_(Polynomial::Ones(1)), denominator_(Polynomial::Ones(1)) {}

TransferFunction::TransferFunction(Polynomial numerator, Polynomial denominator)
    : numerator_(trim(numerator)), denominator_(trim(denominator)) {}

TransferFunction TransferFunction::gain(double k) {
  return TransferFunction(Polynomial::Constant(1, k), Polynomial::Ones(1));
}

std::complex<double> TransferFunction::evaluate(std::complex<double> s) const {
  return plant::evaluate(numerator_, s) / plant::evaluate(denominator_, s);
}

double TransferFunction::dc_gain() const {
  const double d = denominator_[0];
  const double n = numerator_[0];
  if (d == 0.0) return n == 0.0 ? std::numeric_limits<double>::quiet_NaN()
                                : (n > 0 ? 1.0 : -1.0) * std::numeric_limits<double>::infinity();
  return n / d;
}

TransferFunction TransferFunction::normalized() const {
  const double lead = denominator_[denominator_.size() - 1];
  return TransferFunction(numerator_ / lead, denominator_ / lead);
}

TransferFunction series(const TransferFunction& g1, const TransferFunction& g2) {
  return TransferFunction(multiply(g1.numerator(), g2.numerator()),
                          multiply(g1.denominator(), g2.denominator()));
}

TransferFunction parallel(const TransferFunction& g1, const TransferFunction& g2) {
  return TransferFunction(add(multiply(g1.numerator(), g2.denominator()),
                              multiply(g2.numerator(), g1.denominator())),
                          multiply(g1.denominator(), g2.denominator()));
}

TransferFunction feedback(const TransferFunction& g, const TransferFunction& h) {
  return TransferFunction(multiply(g.numerator(), h.denominator()),
                          add(multiply(g.denominator(), h.denominator()),
                              multiply(g.numerator(), h.numerator())));
}

TransferFunction feedback(const TransferFunction& g) {
  return TransferFunction(g.numerator(), add(g.denominator(), g.numerator()));
}

TransferFunction operator*(const TransferFunction& a, const TransferFunction& b) {
  return series(a, b);
}
TransferFunction operator+(const TransferFunction& a, const TransferFunction& b) {
  return parallel(a, b);
}
TransferFunction operator*(double k, const TransferFunction& g) {
  return TransferFunction(scale(g.numerator(), k), g.denominator());
}

}  // namespace bcisim::plant
