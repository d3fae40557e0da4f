#pragma once
// Discrete Fourier transform of any length: iterative radix-2 for powers of two, Bluestein's
// chirp-z (a circular convolution by three power-of-two FFTs) otherwise, so windows of 200, 250
// or 400 samples cost O(n log n) with errors of a few ulps times log n.
// Conventions as numpy.fft: X(k) = sum x(n) e^{-j 2 pi k n / N}; the inverse divides by N.
#include <complex>
#include <vector>

namespace bcisim::dsp {

std::vector<std::complex<double>> fft(const std::vector<std::complex<double>>& x);
std::vector<std::complex<double>> ifft(const std::vector<std::complex<double>>& x);

}  // namespace bcisim::dsp
