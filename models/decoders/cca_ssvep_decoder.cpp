#include "models/decoders/cca_ssvep_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "models/dsp/iir_design.hpp"
#include "models/dsp/sos_filtfilt.hpp"

namespace bcisim::decoders {

namespace {

// The rows of m (variables x samples) centred and laid out as columns: samples x variables.
Eigen::MatrixXd centred_columns(const Eigen::MatrixXd& m) { return (m.colwise() - m.rowwise().mean()).transpose(); }

// Orthonormal basis of the column space of a (n x p): the first rank columns of Q of a
// column-pivoting QR. The pivoting reveals the rank (Eigen's default threshold, relative to the
// largest pivot), so a constant or duplicated channel does not contribute an arbitrary direction
// of Q that would inflate the correlation.
Eigen::MatrixXd orthonormal_basis(const Eigen::MatrixXd& a) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.householderQ() * Eigen::MatrixXd::Identity(a.rows(), qr.rank());
}

// The canonical correlations are the singular values of Qx^T Qy (the cosines of the principal
// angles between the two column spaces); the largest, clamped against rounding to [0, 1].
double largest_cosine(const Eigen::MatrixXd& qx_t_qy) {
  if (qx_t_qy.size() == 0) return 0.0;  // a side without variance
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(qx_t_qy);  // singular values only
  return std::clamp(svd.singularValues()(0), 0.0, 1.0);
}

void check_options(const CcaSsvepDecoderOptions& o) {
  if (o.channels.empty()) throw std::invalid_argument("cca ssvep decoder: no channels");
  if (!(o.window_s > 0.0)) throw std::invalid_argument("cca ssvep decoder: window_s must be > 0");
  if (!(o.low_hz > 0.0 && o.low_hz < o.high_hz && o.high_hz < o.fs_hz / 2.0)) {
    throw std::invalid_argument("cca ssvep decoder: the band must satisfy 0 < low_hz < high_hz < fs_hz / 2");
  }
  if (!(o.processing_time_s >= 0.0)) throw std::invalid_argument("cca ssvep decoder: processing_time_s must be >= 0");
  for (double low : o.sub_band_low_hz) {
    if (!(low > 0.0 && low < o.sub_band_high_hz && o.sub_band_high_hz < o.fs_hz / 2.0)) {
      throw std::invalid_argument("cca ssvep decoder: every sub-band must satisfy 0 < low < sub_band_high_hz < fs_hz / 2");
    }
  }
  if (!o.sub_band_low_hz.empty() && (o.sub_band_order < 1 || !(o.sub_band_ripple_db > 0.0) || !std::isfinite(o.weight_a) ||
                                     !std::isfinite(o.weight_b))) {
    throw std::invalid_argument("cca ssvep decoder: the filter bank needs order >= 1, ripple > 0 dB and finite weights");
  }
}

// The window length of validated options (so that a bad window_s is reported as such).
int checked_samples(const CcaSsvepDecoderOptions& o) {
  check_options(o);
  return static_cast<int>(std::lround(o.window_s * o.fs_hz));
}

ml::Lda make_lda() {
  ml::LdaParams p;
  p.solver = ml::LdaSolver::kLsqr;  // shrinkage needs lsqr (as sklearn)
  p.shrinkage = ml::LdaShrinkage::kLedoitWolf;
  return ml::Lda(p);
}

}  // namespace

// ---- references and correlations -------------------------------------------------------------

CcaReferences::CcaReferences(const std::vector<double>& stimulus_hz, int harmonics, double fs_hz, int samples) {
  if (stimulus_hz.empty()) throw std::invalid_argument("cca references: no stimulus frequency");
  if (harmonics < 1) throw std::invalid_argument("cca references: harmonics must be >= 1");
  if (!(fs_hz > 0.0)) throw std::invalid_argument("cca references: fs_hz must be > 0");
  if (samples < 2) throw std::invalid_argument("cca references: a window needs at least 2 samples");
  const double nyquist = fs_hz / 2.0;
  std::vector<Eigen::MatrixXd> bases;
  Eigen::Index total = 0;
  for (double f : stimulus_hz) {
    if (!(f > 0.0)) throw std::invalid_argument("cca references: stimulus frequencies must be > 0");
    int kept = 0;
    while (kept < harmonics && (kept + 1) * f < nyquist) ++kept;  // h f < fs / 2 (see the header)
    if (kept == 0) {
      throw std::invalid_argument("cca references: " + std::to_string(f) + " Hz is at or above the Nyquist frequency");
    }
    Eigen::MatrixXd y(2 * kept, samples);
    for (int h = 1; h <= kept; ++h) {
      for (int i = 0; i < samples; ++i) {
        const double arg = 2.0 * std::numbers::pi * h * f * (static_cast<double>(i) / fs_hz);
        y(2 * (h - 1), i) = std::sin(arg);
        y(2 * (h - 1) + 1, i) = std::cos(arg);
      }
    }
    bases.push_back(orthonormal_basis(centred_columns(y)));
    offset_.push_back(total);
    rank_.push_back(bases.back().cols());
    total += bases.back().cols();
    signals_.push_back(std::move(y));
  }
  bases_.resize(samples, total);
  for (std::size_t k = 0; k < bases.size(); ++k) bases_.middleCols(offset_[k], rank_[k]) = bases[k];
  samples_ = samples;
}

Eigen::MatrixXd CcaReferences::basis(int k) const {
  const auto i = static_cast<std::size_t>(k);
  return bases_.middleCols(offset_.at(i), rank_.at(i));
}

double canonical_correlation(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
  if (x.cols() != y.cols()) throw std::invalid_argument("canonical_correlation: x and y differ in sample count");
  const Eigen::MatrixXd qx = orthonormal_basis(centred_columns(x));
  const Eigen::MatrixXd qy = orthonormal_basis(centred_columns(y));
  return largest_cosine(qx.transpose() * qy);
}

Eigen::VectorXd cca_correlations(const Eigen::MatrixXd& window, const CcaReferences& references) {
  if (window.cols() != references.samples()) {
    throw std::invalid_argument("cca_correlations: window has " + std::to_string(window.cols()) + " samples, the references " +
                                std::to_string(references.samples()));
  }
  // One QR of the window serves every frequency: Q^T applied to all reference bases at once, of
  // which the first rank(X) rows are Qx^T Qy_f side by side.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(centred_columns(window));
  const Eigen::MatrixXd projected = (qr.householderQ().adjoint() * references.bases_).topRows(qr.rank());
  Eigen::VectorXd rho(references.frequency_count());
  for (std::size_t k = 0; k < references.rank_.size(); ++k) {
    rho(static_cast<Eigen::Index>(k)) = largest_cosine(projected.middleCols(references.offset_[k], references.rank_[k]));
  }
  return rho;
}

// ---- the decoder ------------------------------------------------------------------------------

CcaSsvepDecoder::CcaSsvepDecoder() : CcaSsvepDecoder(CcaSsvepDecoderOptions{}) {}

CcaSsvepDecoder::CcaSsvepDecoder(const CcaSsvepDecoderOptions& options)
    : options_(options),
      references_(options.stimulus_hz, options.harmonics, options.fs_hz, checked_samples(options)),
      lda_(make_lda()) {
  update_spec();
}

void CcaSsvepDecoder::update_spec() {
  // PreprocessSpec's defaults (CAR, N = 3 i.e. 6th order, 1 dB ripple, 60 dB) as SsvepDecoder.
  spec_ = PreprocessSpec{};
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
  bank_.clear();
  for (double low : options_.sub_band_low_hz) {
    bank_.push_back(dsp::design_cheby1(options_.sub_band_order, options_.sub_band_ripple_db,
                                       dsp::BandSpec{dsp::BandType::kBandpass, low, options_.sub_band_high_hz}, options_.fs_hz));
  }
}

CcaSsvepDecoderOptions fbcca_options(CcaSsvepDecoderOptions base) {
  base.sub_band_low_hz = {6.0, 12.0, 18.0, 24.0, 30.0};
  base.sub_band_high_hz = 80.0;
  base.harmonics = 5;
  base.low_hz = 3.0;
  base.high_hz = 90.0;
  return base;
}

std::vector<int> CcaSsvepDecoder::labels() const {
  std::vector<int> out;
  for (int k = 0; k <= static_cast<int>(options_.stimulus_hz.size()); ++k) out.push_back(k);
  return out;
}

void CcaSsvepDecoder::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size()) || window.cols() != window_samples()) {
    throw std::invalid_argument("cca ssvep decoder: window must be " + std::to_string(options_.channels.size()) + " x " +
                                std::to_string(window_samples()) + ", got " + std::to_string(window.rows()) + " x " +
                                std::to_string(window.cols()));
  }
}

Eigen::VectorXd CcaSsvepDecoder::correlations(const Eigen::MatrixXd& window) const {
  check_window(window);
  return features(window, references_);
}

Eigen::VectorXd CcaSsvepDecoder::features(const Eigen::MatrixXd& data, const CcaReferences& references) const {
  if (bank_.empty()) return cca_correlations(data, references);
  // FBCCA, Chen et al. 2015 eq. (6)-(7): sum_n (n^-a + b) rho_k(n)^2.
  Eigen::VectorXd combined = Eigen::VectorXd::Zero(references.frequency_count());
  for (std::size_t n = 0; n < bank_.size(); ++n) {
    const double w = std::pow(static_cast<double>(n + 1), -options_.weight_a) + options_.weight_b;
    combined += w * cca_correlations(dsp::sosfiltfilt_rows(bank_[n], data), references).array().square().matrix();
  }
  return combined;
}

int CcaSsvepDecoder::argmax_frequency(const Eigen::MatrixXd& window) const {
  Eigen::Index best = 0;
  correlations(window).maxCoeff(&best);  // first maximum
  return static_cast<int>(best) + 1;
}

void CcaSsvepDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic fit*/) {
  if (epochs.empty()) throw std::invalid_argument("cca ssvep decoder: no calibration epochs");
  const Eigen::Index rows = epochs.front().data.rows();
  const Eigen::Index cols = epochs.front().data.cols();
  if (rows != static_cast<Eigen::Index>(options_.channels.size())) {
    throw std::invalid_argument("cca ssvep decoder: epochs must have one row per decoder channel");
  }
  const int frequencies = static_cast<int>(options_.stimulus_hz.size());
  const auto samples = static_cast<int>(cols);
  CcaReferences references = samples == window_samples()
                                 ? references_
                                 : CcaReferences(options_.stimulus_hz, options_.harmonics, options_.fs_hz, samples);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), frequencies);
  ml::Labels y;
  std::vector<bool> seen(static_cast<std::size_t>(frequencies) + 1, false);

  for (std::size_t i = 0; i < epochs.size(); ++i) {
    const Epoch& e = epochs[i];
    if (e.data.rows() != rows || e.data.cols() != cols) throw std::invalid_argument("cca ssvep decoder: epochs differ in shape");
    if (e.label < 0 || e.label > frequencies) {
      throw std::invalid_argument("cca ssvep decoder: labels must be 0.." + std::to_string(frequencies));
    }
    seen[static_cast<std::size_t>(e.label)] = true;
    x.row(static_cast<Eigen::Index>(i)) = features(e.data, references).transpose();
    y.push_back(e.label);
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end()) {
    throw std::invalid_argument("cca ssvep decoder: every label 0.." + std::to_string(frequencies) +
                                " must occur in the calibration epochs");
  }
  ml::Lda lda = make_lda();
  lda.fit(x, y);
  references_ = std::move(references);
  lda_ = std::move(lda);
}

Decision CcaSsvepDecoder::decide(const Eigen::VectorXd& correlations) const {
  if (!calibrated()) throw std::logic_error("cca ssvep decoder: decide() before calibrate()");
  const Eigen::MatrixXd scores = lda_.decision_function(correlations.transpose());
  const ml::Labels& classes = lda_.classes();
  if (scores.cols() == 1) {
    // Two classes (one stimulus frequency): the score of classes[1], sklearn's rule.
    const double s = scores(0, 0);
    return s > 0.0 ? Decision{classes[1], s} : Decision{classes[0], -s};
  }
  Eigen::Index best = 0;
  for (Eigen::Index c = 1; c < scores.cols(); ++c) {
    if (scores(0, c) > scores(0, best)) best = c;  // first maximum, as Classifier::predict
  }
  double runner_up = -std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < scores.cols(); ++c) {
    if (c != best) runner_up = std::max(runner_up, scores(0, c));
  }
  return {classes[static_cast<std::size_t>(best)], scores(0, best) - runner_up};
}

Decision CcaSsvepDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("cca ssvep decoder: decode() before calibrate()");
  if (!finite_window(window)) return rejected_window();
  return decide(correlations(window));
}

nlohmann::json CcaSsvepDecoder::to_json() const {
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"stimulus_hz", options_.stimulus_hz}, {"harmonics", options_.harmonics},
                  {"fs_hz", options_.fs_hz},             {"window_s", options_.window_s},
                  {"channels", options_.channels},       {"low_hz", options_.low_hz},
                  {"high_hz", options_.high_hz},         {"processing_time_s", options_.processing_time_s}};
  // FBCCA's filter bank (standard CCA writes none, so its models are unchanged).
  if (!options_.sub_band_low_hz.empty()) {
    j["options"]["sub_band_low_hz"] = options_.sub_band_low_hz;
    j["options"]["sub_band_high_hz"] = options_.sub_band_high_hz;
    j["options"]["sub_band_order"] = options_.sub_band_order;
    j["options"]["sub_band_ripple_db"] = options_.sub_band_ripple_db;
    j["options"]["weight_a"] = options_.weight_a;
    j["options"]["weight_b"] = options_.weight_b;
  }
  // The references are a function of the options and the window length: rebuilt on load.
  j["window_samples"] = window_samples();
  j["lda"] = calibrated() ? lda_.to_json() : nlohmann::json(nullptr);
  return j;
}

void CcaSsvepDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) throw std::invalid_argument("cca ssvep decoder: JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  CcaSsvepDecoderOptions opt;
  opt.stimulus_hz = o.at("stimulus_hz").get<std::vector<double>>();
  opt.harmonics = o.at("harmonics").get<int>();
  opt.fs_hz = o.at("fs_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.processing_time_s = o.at("processing_time_s").get<double>();
  if (o.contains("sub_band_low_hz")) {
    opt.sub_band_low_hz = o.at("sub_band_low_hz").get<std::vector<double>>();
    opt.sub_band_high_hz = o.at("sub_band_high_hz").get<double>();
    opt.sub_band_order = o.at("sub_band_order").get<int>();
    opt.sub_band_ripple_db = o.at("sub_band_ripple_db").get<double>();
    opt.weight_a = o.at("weight_a").get<double>();
    opt.weight_b = o.at("weight_b").get<double>();
  }
  CcaSsvepDecoder loaded(opt);  // validates the options
  const int samples = j.at("window_samples").get<int>();
  if (samples != loaded.window_samples()) {
    loaded.references_ = CcaReferences(opt.stimulus_hz, opt.harmonics, opt.fs_hz, samples);
  }
  if (const nlohmann::json& l = j.at("lda"); !l.is_null()) {
    loaded.lda_.load_json(l);
    if (loaded.lda_.n_features() != static_cast<int>(opt.stimulus_hz.size()) || loaded.lda_.classes() != loaded.labels()) {
      throw std::invalid_argument("cca ssvep decoder: the saved LDA does not match the stimulus frequencies");
    }
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
