#pragma once
// Grouping of a DIGITAL zpk into second-order sections, reproducing scipy.signal.zpk2sos with its
// default pairing='nearest' (so that a design equals scipy's sos row by row, not only in response):
//   * pad poles/zeros with roots at the origin to equal, even counts;
//   * keep one root of each conjugate pair, complex pairs first sorted by real part then reals
//     (scipy's _cplxreal, relative tolerance 100 eps);
//   * fill sections from the LAST to the first, each time taking the remaining pole closest to the
//     unit circle and pairing it with its nearest zero, so that the sections with the most
//     resonant poles come last (they see a signal already attenuated by the earlier sections);
//   * the overall gain multiplies the first section's numerator.
#include "models/dsp/sos.hpp"
#include "models/dsp/zpk.hpp"

namespace bcisim::dsp {

Sos zpk_to_sos(const Zpk& digital);

}  // namespace bcisim::dsp
