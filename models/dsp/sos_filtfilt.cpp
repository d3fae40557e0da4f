#include "models/dsp/sos_filtfilt.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/dsp/sos_filter.hpp"

namespace bcisim::dsp {

Eigen::MatrixX2d sosfilt_zi(const Sos& sos) {
  Eigen::MatrixX2d zi(sos.rows(), 2);
  double scale = 1.0;
  for (Eigen::Index s = 0; s < sos.rows(); ++s) {
    const double a0 = sos(s, 3);
    const double b0 = sos(s, 0) / a0, b1 = sos(s, 1) / a0, b2 = sos(s, 2) / a0;
    const double a1 = sos(s, 4) / a0, a2 = sos(s, 5) / a0;
    // lfilter_zi: (I - A^T) zi = b[1:] - a[1:] b0 with the companion matrix A of a. For DF2T and
    // a constant unit input the states satisfy z0 = b1 - a1 y + z1, z1 = b2 - a2 y with the DC
    // output y = H(1) = b0 + z0, which solves in closed form.
    const double r0 = b1 - a1 * b0;
    const double r1 = b2 - a2 * b0;
    const double z0 = (r0 + r1) / (1.0 + a1 + a2);
    zi(s, 0) = scale * z0;
    zi(s, 1) = scale * (r1 - a2 * z0);
    scale *= (sos(s, 0) + sos(s, 1) + sos(s, 2)) / (sos(s, 3) + sos(s, 4) + sos(s, 5));
  }
  return zi;
}

Eigen::Index sosfiltfilt_padlen(const Sos& sos) {
  Eigen::Index ntaps = 2 * sos.rows() + 1;
  Eigen::Index b2_zero = 0;
  Eigen::Index a2_zero = 0;
  for (Eigen::Index s = 0; s < sos.rows(); ++s) {
    b2_zero += sos(s, 2) == 0.0 ? 1 : 0;
    a2_zero += sos(s, 5) == 0.0 ? 1 : 0;
  }
  ntaps -= std::min(b2_zero, a2_zero);
  return 3 * ntaps;
}

Eigen::VectorXd sosfiltfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const Eigen::Index edge = sosfiltfilt_padlen(sos);
  const Eigen::Index n = x.size();
  if (n <= edge) {
    throw std::invalid_argument("sosfiltfilt: the signal must be longer than the pad length");
  }
  // Odd extension: left 2 x0 - x[edge..1], right 2 x[n-1] - x[n-2..n-1-edge].
  Eigen::VectorXd ext(n + 2 * edge);
  for (Eigen::Index i = 0; i < edge; ++i) ext(i) = 2.0 * x(0) - x(edge - i);
  ext.segment(edge, n) = x;
  for (Eigen::Index i = 0; i < edge; ++i) ext(edge + n + i) = 2.0 * x(n - 1) - x(n - 2 - i);

  const Eigen::MatrixX2d zi = sosfilt_zi(sos);
  Eigen::MatrixX2d z = zi * ext(0);
  Eigen::VectorXd y = sosfilt(sos, ext, z);
  Eigen::VectorXd reversed = y.reverse();
  z = zi * reversed(0);
  y = sosfilt(sos, reversed, z);
  return y.reverse().segment(edge, n);
}

Eigen::MatrixXd sosfiltfilt_rows(const Sos& sos, const Eigen::Ref<const Eigen::MatrixXd>& x) {
  Eigen::MatrixXd out(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.rows(); ++c) {
    const Eigen::VectorXd row = x.row(c).transpose();
    out.row(c) = sosfiltfilt(sos, row).transpose();
  }
  return out;
}

}  // namespace bcisim::dsp
