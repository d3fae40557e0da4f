#include "models/dsp/sos_filter.hpp"

#include <stdexcept>

namespace bcisim::dsp {
namespace {

Sos normalised(const Sos& sos) {
  if (sos.rows() == 0) throw std::invalid_argument("SosFilter: no sections");
  Sos out = sos;
  for (Eigen::Index s = 0; s < out.rows(); ++s) {
    const double a0 = out(s, 3);
    if (a0 == 0.0) throw std::invalid_argument("SosFilter: a0 = 0");
    if (a0 != 1.0) out.row(s) /= a0;
  }
  return out;
}

// The DF2T cascade over n samples with strides, state z[2 s], z[2 s + 1] per section.
inline void run_cascade(const Sos& sos, double* z, const double* x, Eigen::Index x_stride, double* y,
                        Eigen::Index y_stride, Eigen::Index n) {
  const Eigen::Index n_sec = sos.rows();
  const double* c = sos.data();  // row-major: section s at c + 6 s
  for (Eigen::Index t = 0; t < n; ++t) {
    double cur = x[t * x_stride];
    for (Eigen::Index s = 0; s < n_sec; ++s) {
      const double* k = c + 6 * s;
      double* zs = z + 2 * s;
      const double next = k[0] * cur + zs[0];
      zs[0] = k[1] * cur - k[4] * next + zs[1];
      zs[1] = k[2] * cur - k[5] * next;
      cur = next;
    }
    y[t * y_stride] = cur;
  }
}

}  // namespace

SosFilter::SosFilter(const Sos& sos, int n_channels)
    : sos_(normalised(sos)), state_(Eigen::MatrixXd::Zero(n_channels, 2 * sos.rows())) {
  if (n_channels < 1) throw std::invalid_argument("SosFilter: need at least one channel");
}

void SosFilter::set_state(const Eigen::Ref<const Eigen::MatrixXd>& state) {
  if (state.rows() != state_.rows() || state.cols() != state_.cols()) {
    throw std::invalid_argument("SosFilter::set_state: shape must be channels x (2 sections)");
  }
  state_ = state;
}

void SosFilter::reset() { state_.setZero(); }

void SosFilter::process(const Eigen::Ref<const Eigen::MatrixXd>& in,
                        Eigen::Ref<Eigen::MatrixXd> out) {
  if (in.rows() != state_.rows() || out.rows() != in.rows() || out.cols() != in.cols()) {
    throw std::invalid_argument("SosFilter::process: blocks must be channels x samples");
  }
  // Per channel, the state is copied to a small contiguous buffer (at most 2 x 16 sections on the
  // stack) so the inner loop works on registers rather than on a strided row of state_.
  constexpr Eigen::Index kMaxStackSections = 16;
  double local[2 * kMaxStackSections];
  const Eigen::Index n_state = state_.cols();
  for (Eigen::Index c = 0; c < in.rows(); ++c) {
    double* z = n_state <= 2 * kMaxStackSections ? local : nullptr;
    Eigen::VectorXd heap;  // only for cascades longer than 16 sections
    if (z == nullptr) {
      heap.resize(n_state);
      z = heap.data();
    }
    for (Eigen::Index j = 0; j < n_state; ++j) z[j] = state_(c, j);
    run_cascade(sos_, z, in.data() + c * in.innerStride(), in.outerStride(),
                out.data() + c * out.innerStride(), out.outerStride(), in.cols());
    for (Eigen::Index j = 0; j < n_state; ++j) state_(c, j) = z[j];
  }
}

void SosFilter::process_in_place(Eigen::Ref<Eigen::MatrixXd> block) { process(block, block); }

double SosFilter::process_sample(int channel, double x) {
  if (channel < 0 || channel >= n_channels()) throw std::out_of_range("SosFilter: channel");
  double y = 0.0;
  double z[2];
  // Rows of state_ are strided in column-major storage: update section by section.
  for (Eigen::Index s = 0; s < sos_.rows(); ++s) {
    z[0] = state_(channel, 2 * s);
    z[1] = state_(channel, 2 * s + 1);
    const double* k = sos_.data() + 6 * s;
    y = k[0] * x + z[0];
    state_(channel, 2 * s) = k[1] * x - k[4] * y + z[1];
    state_(channel, 2 * s + 1) = k[2] * x - k[5] * y;
    x = y;
  }
  return y;
}

Eigen::VectorXd sosfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x) {
  Eigen::MatrixX2d zi = Eigen::MatrixX2d::Zero(sos.rows(), 2);
  return sosfilt(sos, x, zi);
}

Eigen::VectorXd sosfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::MatrixX2d& zi) {
  const Sos norm = normalised(sos);
  if (zi.rows() != norm.rows()) throw std::invalid_argument("sosfilt: zi must be sections x 2");
  Eigen::VectorXd z(2 * norm.rows());
  for (Eigen::Index s = 0; s < norm.rows(); ++s) {
    z(2 * s) = zi(s, 0);
    z(2 * s + 1) = zi(s, 1);
  }
  Eigen::VectorXd y(x.size());
  run_cascade(norm, z.data(), x.data(), x.innerStride(), y.data(), 1, x.size());
  for (Eigen::Index s = 0; s < norm.rows(); ++s) {
    zi(s, 0) = z(2 * s);
    zi(s, 1) = z(2 * s + 1);
  }
  return y;
}

}  // namespace bcisim::dsp
