#pragma once
// Zero-phase (forward-backward) filtering for offline use, matching scipy.signal.sosfiltfilt with
// its defaults padtype='odd' and padlen = 3 (2 n_sections + 1 - min(#(b2 = 0), #(a2 = 0))):
//   1. extend both ends by odd reflection about the end samples (2 x[0] - x[k], ...);
//   2. filter forward from the steady state of a step of height x_ext[0] (sosfilt_zi scaled);
//   3. filter the reversed result backward from the steady state of its first sample;
//   4. reverse and drop the padding.
// The response is |H|^2 with zero phase; the padding and initial states suppress the edge
// transients that a plain forward-backward pass would show.
#include <Eigen/Core>

#include "models/dsp/sos.hpp"

namespace bcisim::dsp {

// Initial state (sections x 2) of the step-response steady state for a unit step
// (scipy.signal.sosfilt_zi): section i gets lfilter_zi of its coefficients times the DC gain of
// sections 0..i-1.
Eigen::MatrixX2d sosfilt_zi(const Sos& sos);

// The default pad length as scipy computes it.
Eigen::Index sosfiltfilt_padlen(const Sos& sos);

// Throws std::invalid_argument when x.size() <= padlen (scipy raises ValueError then).
Eigen::VectorXd sosfiltfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x);
// Row-wise on a channels x samples block.
Eigen::MatrixXd sosfiltfilt_rows(const Sos& sos, const Eigen::Ref<const Eigen::MatrixXd>& x);

}  // namespace bcisim::dsp
