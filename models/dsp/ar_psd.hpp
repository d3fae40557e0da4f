#pragma once
// Power spectral density of an AR model, eq. (4) of Rakshit et al. 2020 with the sampling period
// made explicit (the paper's "sigma^2 Delta(n)" and "e^{-i k omega t}" read as sigma^2 T and
// e^{-j 2 pi f k T}):
//
//   P(f) = sigma^2 T / |1 + sum_{k=1..p} a(k) e^{-j 2 pi f k T}|^2,   T = 1 / fs,
//
// in signal units^2 per Hz. This is the TWO-SIDED density (integrates to the signal variance over
// -fs/2..fs/2); the one-sided density, which integrates over 0..fs/2, is twice it for 0 < f < fs/2.
// The frequency grid is arbitrary (the SSVEP features use f +- 0.5 Hz in 0.1 Hz steps at f, 2f, 3f).
#include <vector>

#include "models/dsp/yule_walker.hpp"

namespace bcisim::dsp {

enum class PsdSides { kTwoSided, kOneSided };

std::vector<double> ar_psd(const ArModel& model, const std::vector<double>& freqs_hz, double fs_hz,
                           PsdSides sides = PsdSides::kTwoSided);

}  // namespace bcisim::dsp
