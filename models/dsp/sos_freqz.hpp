#pragma once
// Frequency response of a section cascade at arbitrary frequencies (scipy.signal.sosfreqz with
// worN = freqs and fs): H(f) = prod_s (b0 + b1 z^-1 + b2 z^-2) / (a0 + a1 z^-1 + a2 z^-2),
// z^-1 = exp(-j 2 pi f / fs).
#include <complex>
#include <vector>

#include "models/dsp/sos.hpp"

namespace bcisim::dsp {

std::vector<std::complex<double>> sos_freqz(const Sos& sos, const std::vector<double>& freqs_hz,
                                            double fs_hz);

}  // namespace bcisim::dsp
