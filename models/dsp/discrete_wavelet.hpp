#pragma once
// Discrete wavelet transform (Mallat's two-channel filter bank) with the semantics of PyWavelets
// (pywt.dwt / idwt / wavedec / waverec / dwt_max_level / Wavelet('dbN'), pywt 1.x), written for
// paper 3 (Bhattacharyya et al., "energy trajectory MI", Section 3.3): C3 and C4 at 250 Hz are
// decomposed with Daubechies-4 (db4, 8 taps) and the "percentage energy distribution" of the
// detail levels D3 and D4 forms the 2 x 2 feature vector.
//
// Why hand-written: Debian has no well-kept C++ DWT library that matches pywt. GSL's gsl_wavelet
// (the only packaged candidate) does periodic boundaries on power-of-two lengths only, while the
// online windows of the paper are 125 samples (500 ms at 250 Hz, Section 3.2) and pywt's default
// boundary is half-sample symmetric. The filters are derived here by spectral factorisation (see
// daubechies()), and the boundary handling follows pywt's documented signal-extension modes; the
// oracle (tests/oracle/test_wavelet_oracle.py) compares everything with pywt itself.
//
// Conventions (pywt's, so that numbers compare one to one):
//   * analysis, non-periodization modes: for a signal x of N samples and a decomposition filter
//     f of L taps, the full convolution (f * x_ext) is kept at the odd indices 1, 3, 5, ...:
//       c[o] = sum_{j=0}^{L-1} f[j] x_ext[2 o + 1 - j],   o = 0 .. floor((N + L - 1) / 2) - 1,
//     x_ext being x extended past both ends by the mode;
//   * periodization: an odd-length x is first padded with a copy of its last sample (N' = N + 1),
//     then c[o] = sum_j f[j] x[(L/2 + 2 o - j) mod N'], o = 0 .. N'/2 - 1 = ceil(N / 2) - 1;
//     with an orthonormal wavelet this transform is orthogonal (Parseval) for even N;
//   * synthesis is the adjoint: every coefficient c[o] adds c[o] r[m] at position 2 o + m - (L - 2)
//     (non-periodization; positions outside [0, 2 n_c - L + 2) are dropped, so an odd N comes back
//     with one extra sample, as in pywt) or at (2 o + 1 - L/2 + m) mod 2 n_c (periodization).
//
// Frequency bands of the levels (ideal half-band splitting; the db4 bands overlap in practice).
// Level j covers [fs / 2^(j+1), fs / 2^j]; at paper 3's fs = 250 Hz:
//   D1 62.5-125 Hz, D2 31.25-62.5 Hz, D3 15.6-31.25 Hz, D4 7.8-15.6 Hz, A4 0-7.8 Hz.
// The paper keeps D3 and D4 "because the motor imagery signals are predominant at 8-12 Hz and
// 16-24 Hz" (Section 3.3): the mu rhythm falls in D4, the beta band in D3. Level 4 is also the
// deepest that pywt allows for db4 on a 125-sample window: dwt_max_level(125, 8) = 4.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bcisim::dsp {

// A real orthogonal wavelet's four filters, in pywt's order (pywt.Wavelet(name).dec_lo etc.).
// Named DiscreteWavelet, not Wavelet: cwt.hpp already declares bcisim::dsp::Wavelet (the enum of
// continuous wavelets), and one name for two types would not compile where both are included.
struct DiscreteWavelet {
  std::string name;            // "db4"
  std::vector<double> dec_lo;  // analysis low-pass (time-reversed scaling filter)
  std::vector<double> dec_hi;  // analysis high-pass
  std::vector<double> rec_lo;  // synthesis low-pass = the scaling filter h, sum h = sqrt(2)
  std::vector<double> rec_hi;  // synthesis high-pass
  int filter_length() const { return static_cast<int>(dec_lo.size()); }
};

// Largest Daubechies order provided (pywt goes to db38). The oracle checks all of db1..db20
// against pywt: they agree to 1e-15 (bit for bit up to db7); paper 3 needs db4 only.
constexpr int kMaxDaubechiesOrder = 20;

// Daubechies' extremal-phase (minimum-phase) wavelet with `order` vanishing moments and
// 2 * order taps, pywt naming (db1 = Haar, db4 = 8 taps). Computed once, on first use, by
// Daubechies' spectral factorisation (Ten Lectures on Wavelets, 1992, Sec. 6.1): the roots of
// P(y) = sum_{k<order} C(order-1+k, k) y^k, y = sin^2(w/2), mapped to z by z + 1/z = 2 - 4y and
// kept inside the unit circle; h = normalised coefficients of (1 + z^-1)^order prod (1 - z_k z^-1).
// Returns a reference to a process-wide immutable table (thread-safe initialisation). Throws
// std::invalid_argument for an order outside 1 .. kMaxDaubechiesOrder.
const DiscreteWavelet& daubechies(int order);

// pywt's signal-extension modes (pywt.Modes), x = x[0..N-1]:
enum class WaveletExtension {
  kZero,           // 'zero':          ... 0 0 | x | 0 0 ...
  kConstant,       // 'constant':      ... x0 x0 | x | xN-1 xN-1 ...
  kSymmetric,      // 'symmetric' (pywt's default, half-sample): ... x1 x0 | x | xN-1 xN-2 ...
  kReflect,        // 'reflect' (whole-sample): ... x2 x1 | x | xN-2 xN-3 ...
  kPeriodic,       // 'periodic':      ... xN-2 xN-1 | x | x0 x1 ...
  kPeriodization,  // 'periodization': circular, ceil(N/2) coefficients (odd N: last sample doubled)
};

// Coefficients per band of one dwt level, pywt.dwt_coeff_len: floor((N + L - 1) / 2), or
// ceil(N / 2) for kPeriodization. Throws std::invalid_argument for N < 1 or L < 1.
int dwt_coefficient_count(int n_samples, int filter_length, WaveletExtension mode);

// pywt.dwt_max_level: floor(log2(N / (L - 1))), 0 when N < L - 1: the deepest level whose
// coarsest coefficients are not all affected by the boundary extension ("decomposition stops when
// the signal becomes shorter than the filter"). Throws std::invalid_argument for L < 2 (pywt:
// "invalid wavelet filter length") or N < 0.
int dwt_max_level(int n_samples, int filter_length);

// One level: cA and cD of pywt.dwt(x, wavelet, mode).
struct DwtLevel {
  Eigen::VectorXd approximation;
  Eigen::VectorXd detail;
};

// Throws std::invalid_argument for an empty x.
DwtLevel dwt(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet,
             WaveletExtension mode = WaveletExtension::kSymmetric);

// pywt.idwt(cA, cD, wavelet, mode): 2 n_c - L + 2 samples (2 n_c for kPeriodization). Throws
// std::invalid_argument when the two arrays differ in length, are empty, or are too short for the
// filter (2 n_c - L + 2 < 1).
Eigen::VectorXd idwt(const Eigen::Ref<const Eigen::VectorXd>& approximation,
                     const Eigen::Ref<const Eigen::VectorXd>& detail, const DiscreteWavelet& wavelet,
                     WaveletExtension mode = WaveletExtension::kSymmetric);

// pywt.wavedec's [cA_n, cD_n, ..., cD1], kept as the approximation plus details[0] = D_n
// (coarsest) ... details.back() = D1.
struct WaveletDecomposition {
  Eigen::VectorXd approximation;         // A_n
  std::vector<Eigen::VectorXd> details;  // D_n ... D1

  int levels() const { return static_cast<int>(details.size()); }
  // D_level, level = 1 (finest) .. levels(); throws std::invalid_argument otherwise.
  const Eigen::VectorXd& detail(int level) const;
};

// Caller-owned scratch for the cascade (two ping-pong approximation buffers). After the first call
// with a given window length, wavelet and level, a reused workspace and decomposition make
// wavedec allocation-free (each buffer keeps the largest length it has held; the levels use its head).
struct WaveletWorkspace {
  Eigen::VectorXd buffer[2];
};

// pywt.wavedec(x, wavelet, mode, level). Unlike pywt, which only warns when level exceeds
// dwt_max_level(N, L) and then returns coefficients dominated by the boundary extension, this
// refuses: throws std::invalid_argument for level < 1, level > dwt_max_level(x.size(), L), or an
// empty x.
WaveletDecomposition wavedec(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet,
                             int level, WaveletExtension mode = WaveletExtension::kSymmetric);
// The same into `out`, reusing its arrays and the workspace (the online decoder's variant: one
// call per channel every 500 ms).
void wavedec(const Eigen::Ref<const Eigen::VectorXd>& x, const DiscreteWavelet& wavelet, int level,
             WaveletExtension mode, WaveletDecomposition& out, WaveletWorkspace& workspace);

// pywt.waverec([cA_n, cD_n, ..., cD1], wavelet, mode): idwt level by level; where the
// reconstructed approximation is one sample longer than the next detail (odd lengths), its last
// sample is dropped, as pywt does. For an odd-length signal the result has one extra sample
// (pywt's behaviour too): x is its head(x.size()). Throws std::invalid_argument on no levels or
// mismatched lengths.
Eigen::VectorXd waverec(const WaveletDecomposition& decomposition, const DiscreteWavelet& wavelet,
                        WaveletExtension mode = WaveletExtension::kSymmetric);

// Wavelet energy ("percentage energy distribution", paper 3's ref. [35]; in its reference list
// that is Kocaman and Ozdemir 2009, "wavelet energy coefficients", printed as item 36 because
// item 11 is missing): for each coefficient array, in the order [A_n, D_n, ..., D1],
//   E% = 100 * sum(c^2) / (sum of sum(c^2) over all arrays, the approximation included).
// The energy is that of the coefficients (not of reconstructed band signals); with an orthogonal
// wavelet and kPeriodization it is exactly a split of the signal's energy sum(x^2). The entries
// sum to 100. An all-zero signal has no energy to distribute: all entries are 0 (not NaN).
Eigen::VectorXd relative_energy_percent(const WaveletDecomposition& decomposition);

// The D_level entry of relative_energy_percent without building the vector (allocation-free):
// paper 3's features are detail_energy_percent(d, 3) and detail_energy_percent(d, 4) per channel.
// Throws std::invalid_argument for a level outside 1 .. levels().
double detail_energy_percent(const WaveletDecomposition& decomposition, int level);

}  // namespace bcisim::dsp
