#pragma once
// Common spatial patterns for the MI decoder (Rakshit et al. 2020, Section III.C eq. (9), and
// Appendix A), one concept: two-class spatial filters and their log-power features.
//
//  * Csp (classical, eq. (9)): class covariances C_a, C_b of the concatenated epochs of each class,
//    not centred (the paper's C = X X^T of band-passed, zero-mean EEG), divided by the number of
//    samples - 1 (exactly what mne.decoding.CSP cov_est='concat', reg=None computes, checked by
//    tests/oracle/test_csp_oracle.py), optional shrinkage towards trace/p I, then the generalized symmetric eigenproblem
//    C_a w = lambda (C_a + C_b) w (mne: eigh(C0, C0 + C1)). lambda in [0, 1]; lambda -> 1 means
//    large variance for class a. This is the same eigenvector set as the paper's
//    A = C_b^-1 C_a (mu = lambda / (1 - lambda)), with better conditioning. Kept: the `pairs`
//    filters of largest lambda, then the `pairs` filters of smallest lambda. Features:
//    log(mean_t z_k(t)^2), z = W x (mne's transform_into='average_power', log=True; not the
//    normalised log(var_k / sum var)).
//  * ComplexCsp (magnitude-phase CSP, Appendix A, their ref. [43]): the same on the analytic
//    signal x + j H{x}: Hermitian covariances C* = X X^H / (n - 1), the Hermitian generalized
//    eigenproblem C*_a w = lambda (C*_a + C*_b) w solved by Cholesky whitening
//    (C*_a + C*_b = L L^H, M = L^-1 C*_a L^-H Hermitian, w = L^-H v). Appendix A writes it as the
//    eigenvectors of M = C*_b^-1 C*_a found through an SSVD; the Hermitian pencil gives the same
//    eigenvectors with real eigenvalues. Features: log(mean_t |w^H x(t)|^2), the log power of the
//    filtered analytic signal (its squared envelope), so phase differences between channels
//    shape the filters while the feature stays real.
// Feature order, both kinds: [largest lambda first ... ; smallest lambda first ...]; the CSP
// "pair partner" of feature j is pair_partner(j, pairs) (j <-> j + pairs), used by FBCSP's MIBIF.
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace bcisim::decoders {

// Channels x channels X X^T / (n - 1) of the concatenated epochs (each channels x samples, n
// samples in all; not centred), as mne's 'concat' + 'empirical'.
Eigen::MatrixXd concatenated_covariance(const std::vector<Eigen::MatrixXd>& epochs);
// Hermitian X X^H / (n - 1) of concatenated analytic epochs, likewise.
Eigen::MatrixXcd concatenated_covariance(const std::vector<Eigen::MatrixXcd>& epochs);

// Index of the CSP pair partner of feature j for `pairs` pairs.
inline int pair_partner(int j, int pairs) { return j < pairs ? j + pairs : j - pairs; }

class Csp {
 public:
  // class_a, class_b: epochs (channels x samples) of the two classes. pairs: m (2m filters kept;
  // 1 <= m <= channels / 2). shrinkage in [0, 1): C <- (1 - s) C + s trace(C)/p I per class.
  // A singular C_a + C_b (a flat or duplicated channel, fewer samples than channels; smallest /
  // largest eigenvalue below 1e-10) or a non-finite one is refused with std::invalid_argument
  // and its reason: no filters of arbitrary size or NaN. ComplexCsp::fit likewise.
  void fit(const std::vector<Eigen::MatrixXd>& class_a, const std::vector<Eigen::MatrixXd>& class_b, int pairs,
           double shrinkage = 0.0);
  // 2m log-power features of one epoch (channels x samples).
  Eigen::VectorXd features(const Eigen::MatrixXd& epoch) const;

  bool fitted() const { return filters_.size() > 0; }
  int pairs() const { return static_cast<int>(filters_.rows() / 2); }
  const Eigen::MatrixXd& filters() const { return filters_; }         // 2m x channels, rows = w^T
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }  // lambda of each kept filter

  nlohmann::json to_json() const;
  void load_json(const nlohmann::json& j);

 private:
  Eigen::MatrixXd filters_;
  Eigen::VectorXd eigenvalues_;
};

class ComplexCsp {
 public:
  // class_a, class_b: analytic epochs (channels x samples, complex).
  void fit(const std::vector<Eigen::MatrixXcd>& class_a, const std::vector<Eigen::MatrixXcd>& class_b, int pairs,
           double shrinkage = 0.0);
  Eigen::VectorXd features(const Eigen::MatrixXcd& analytic_epoch) const;

  bool fitted() const { return filters_.size() > 0; }
  int pairs() const { return static_cast<int>(filters_.rows() / 2); }
  const Eigen::MatrixXcd& filters() const { return filters_; }  // 2m x channels, rows = w^H
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }

  nlohmann::json to_json() const;
  void load_json(const nlohmann::json& j);

 private:
  Eigen::MatrixXcd filters_;
  Eigen::VectorXd eigenvalues_;
};

// Mutual information (bits) between one real feature and discrete class labels, with the
// class-conditional densities estimated by Gaussian Parzen windows (MIBIF, Ang et al. 2008):
// bandwidth h = (4 / (3 n))^(1/5) sigma (sigma = the feature's SD), I = H(w) - H(w | f) with
// H(w | f) = -1/n sum_i sum_w p(w | f_i) log2 p(w | f_i).
double parzen_mutual_information(const Eigen::VectorXd& feature, const std::vector<int>& labels);

// MIBIF selection: the k features of largest mutual information, each joined by its CSP pair
// partner (features are laid out in blocks of 2 * pairs per band, pair_partner inside a block).
// Returns sorted distinct column indices.
std::vector<int> mibif_select(const Eigen::MatrixXd& x, const std::vector<int>& labels, int k, int pairs);

}  // namespace bcisim::decoders
