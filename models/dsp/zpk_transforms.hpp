#pragma once
// Analogue frequency transforms of a normalised lowpass prototype and the bilinear transform to z,
// on zeros/poles/gain (the zpk forms of scipy.signal.lp2lp_zpk, lp2hp_zpk, lp2bp_zpk, lp2bs_zpk
// and bilinear_zpk). Frequencies are in rad/s of the analogue domain.
#include "models/dsp/zpk.hpp"

namespace bcisim::dsp {

// s -> s / wo.
Zpk lowpass_to_lowpass(const Zpk& prototype, double wo);
// s -> wo / s; the excess poles leave zeros at the origin.
Zpk lowpass_to_highpass(const Zpk& prototype, double wo);
// s -> (s^2 + wo^2) / (s bw): each root r maps to r bw/2 +- sqrt((r bw/2)^2 - wo^2), the order
// doubles and the excess poles leave zeros at the origin; gain times bw^(#poles - #zeros).
Zpk lowpass_to_bandpass(const Zpk& prototype, double wo, double bw);
// s -> s bw / (s^2 + wo^2); the excess poles leave zeros at +-j wo.
Zpk lowpass_to_bandstop(const Zpk& prototype, double wo, double bw);
// s = 2 fs (z - 1) / (z + 1); zeros at infinity map to z = -1.
Zpk bilinear(const Zpk& analog, double fs);

}  // namespace bcisim::dsp
