#pragma once
// Causal filtering by a cascade of second-order sections in Direct Form II transposed, the
// structure and the per-section arithmetic order of scipy.signal.sosfilt:
//   y = b0 x + z0;  z0 <- b1 x - a1 y + z1;  z1 <- b2 x - a2 y.
// DF2T keeps two states per section and is well conditioned for poles near z = 1 (the 0.1 Hz
// edges at 200 Hz of Rakshit et al. 2020, Sec. III.B and III.D) once the filter is in sections.
//
// SosFilter is the online form: one state per channel and section, blocks of channels x samples
// (any block length, including one sample), no allocation after construction.
#include <Eigen/Core>

#include "models/dsp/sos.hpp"

namespace bcisim::dsp {

class SosFilter {
 public:
  // Sections whose a0 differs from 1 are normalised by a0 (sosfilt requires a0 = 1).
  SosFilter(const Sos& sos, int n_channels);

  int n_channels() const { return static_cast<int>(state_.rows()); }
  int n_sections() const { return static_cast<int>(sos_.rows()); }
  const Sos& sos() const { return sos_; }

  // State: row c is channel c, columns [z0, z1] of section 0, then of section 1, ...
  const Eigen::MatrixXd& state() const { return state_; }
  void set_state(const Eigen::Ref<const Eigen::MatrixXd>& state);
  void reset();

  // in and out are channels x samples and may be the same matrix.
  void process(const Eigen::Ref<const Eigen::MatrixXd>& in, Eigen::Ref<Eigen::MatrixXd> out);
  void process_in_place(Eigen::Ref<Eigen::MatrixXd> block);
  double process_sample(int channel, double x);

 private:
  Sos sos_;
  Eigen::MatrixXd state_;
};

// One-shot causal filtering of one signal, zero initial state (sosfilt(sos, x)).
Eigen::VectorXd sosfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x);
// With initial state zi (sections x 2, scipy's zi layout), replaced by the final state.
Eigen::VectorXd sosfilt(const Sos& sos, const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::MatrixX2d& zi);

}  // namespace bcisim::dsp
