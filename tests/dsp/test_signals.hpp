#pragma once
// Deterministic signals shared by the dsp tests.
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace bcisim::dsp::testing {

inline Eigen::VectorXd white_noise(Eigen::Index n, std::uint64_t seed, double sd = 1.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, sd);
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = normal(rng);
  return x;
}

// y(n) = -a1 y(n-1) - a2 y(n-2) + e(n), eq. (2) convention, with a burn-in of 1000 samples.
inline Eigen::VectorXd ar2_process(Eigen::Index n, double a1, double a2, std::uint64_t seed) {
  constexpr Eigen::Index kBurnIn = 1000;
  const Eigen::VectorXd e = white_noise(n + kBurnIn, seed);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n + kBurnIn);
  for (Eigen::Index i = 0; i < n + kBurnIn; ++i) {
    y(i) = e(i) - (i >= 1 ? a1 * y(i - 1) : 0.0) - (i >= 2 ? a2 * y(i - 2) : 0.0);
  }
  return y.tail(n);
}

}  // namespace bcisim::dsp::testing
