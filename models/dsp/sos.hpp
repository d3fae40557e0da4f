#pragma once
// Second-order sections in scipy's layout: one row per section, [b0 b1 b2 a0 a1 a2], with the
// overall gain folded into the first section's numerator (scipy.signal.zpk2sos). a0 is 1 for every
// section produced here; the filters assume it.
#include <Eigen/Core>

namespace bcisim::dsp {

using Sos = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

}  // namespace bcisim::dsp
