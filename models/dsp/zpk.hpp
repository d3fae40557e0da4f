#pragma once
// A rational transfer function as zeros, poles and gain (analogue in s or digital in z).
#include <complex>
#include <vector>

namespace bcisim::dsp {

struct Zpk {
  std::vector<std::complex<double>> zeros;
  std::vector<std::complex<double>> poles;
  double gain = 1.0;
};

}  // namespace bcisim::dsp
