#pragma once
// Digital IIR design in second-order sections with the semantics of
// scipy.signal.ellip / butter / cheby1(N, Wn, btype, output='sos', fs=fs):
//   1. normalised analogue lowpass prototype (analog_prototypes.hpp);
//   2. band edges pre-warped for the bilinear transform, scipy's way: with fs' = 2 (edges as a
//      fraction of Nyquist, Wn = f / (fs/2)), warped = 2 fs' tan(pi Wn / fs') rad/s;
//   3. analogue lowpass -> lowpass/highpass/bandpass/bandstop (zpk_transforms.hpp), bandpass with
//      wo = sqrt(w1 w2) and bw = w2 - w1;
//   4. bilinear transform at fs' = 2 and grouping into sections (zpk_to_sos.hpp).
// A bandpass or bandstop of order N therefore has order 2N and N sections: the paper's "6th order
// elliptical filter" (Rakshit et al. 2020, Sec. III.B-D) is design_ellip(3, 1, 60, ...).
// Edges are where the gain first leaves the passband ripple (-rp_db), not -3 dB points.
// Hand-written because no C++ library in Debian designs elliptic filters in double precision with
// these semantics (liquid-dsp works in float, which is weak for a 0.1 Hz edge at 200 Hz; see
// ../shared/REFERENCE.md, "Filters"). The oracle test (tests/oracle/test_dsp_oracle.py) checks the
// sections against scipy's, row by row.
#include "models/dsp/sos.hpp"
#include "models/dsp/zpk.hpp"

namespace bcisim::dsp {

enum class BandType { kLowpass, kHighpass, kBandpass, kBandstop };

struct BandSpec {
  BandType type = BandType::kBandpass;
  double f1_hz = 0.0;  // the edge for lowpass/highpass; the lower edge for band filters
  double f2_hz = 0.0;  // the upper edge for band filters; unused otherwise
};

// Digital zpk of the design (before grouping into sections).
Zpk design_ellip_zpk(int order_n, double rp_db, double rs_db, const BandSpec& band, double fs_hz);
Zpk design_butter_zpk(int order_n, const BandSpec& band, double fs_hz);
Zpk design_cheby1_zpk(int order_n, double rp_db, const BandSpec& band, double fs_hz);

// scipy.signal.ellip(order_n, rp_db, rs_db, edges, btype, output='sos', fs=fs_hz).
Sos design_ellip(int order_n, double rp_db, double rs_db, const BandSpec& band, double fs_hz);
// scipy.signal.butter(order_n, edges, btype, output='sos', fs=fs_hz); edges at -3 dB.
Sos design_butter(int order_n, const BandSpec& band, double fs_hz);
// scipy.signal.cheby1(order_n, rp_db, edges, btype, output='sos', fs=fs_hz); edges where the gain
// leaves the ripple band (the filter bank of FBCCA, Chen et al. 2015).
Sos design_cheby1(int order_n, double rp_db, const BandSpec& band, double fs_hz);

}  // namespace bcisim::dsp
