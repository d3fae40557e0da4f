#include "models/decoders/trca_ssvep_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "models/dsp/iir_design.hpp"
#include "models/dsp/sos_filtfilt.hpp"
#include "models/ml/json_matrix.hpp"

namespace bcisim::decoders {

namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("trca ssvep decoder: " + why); }

Eigen::MatrixXd centred_rows(const Eigen::MatrixXd& m) { return m.colwise() - m.rowwise().mean(); }

ml::Lda make_lda() {
  ml::LdaParams p;
  p.solver = ml::LdaSolver::kLsqr;  // shrinkage needs lsqr (as sklearn)
  p.shrinkage = ml::LdaShrinkage::kLedoitWolf;
  return ml::Lda(p);
}

std::vector<dsp::Sos> design_bank(const TrcaSsvepDecoderOptions& o) {
  std::vector<dsp::Sos> bank;
  for (double low : o.sub_band_low_hz) {
    bank.push_back(
        dsp::design_cheby1(o.sub_band_order, o.sub_band_ripple_db, dsp::BandSpec{dsp::BandType::kBandpass, low, o.sub_band_high_hz}, o.fs_hz));
  }
  return bank;
}

void check_options(const TrcaSsvepDecoderOptions& o) {
  if (o.stimulus_hz.empty()) fail("no stimulus frequency");
  if (!(o.fs_hz > 0.0) || !std::isfinite(o.fs_hz)) fail("fs_hz must be > 0");
  for (double f : o.stimulus_hz) {
    if (!(f > 0.0 && f < o.fs_hz / 2.0)) fail("every stimulus frequency must be in (0, fs_hz / 2)");
  }
  if (o.channels.size() < 2) fail("TRCA needs at least 2 channels (a spatial filter of one channel is a scalar)");
  if (!(o.window_s > 0.0)) fail("window_s must be > 0");
  if (!(o.low_hz > 0.0 && o.low_hz < o.high_hz && o.high_hz < o.fs_hz / 2.0)) {
    fail("the band must satisfy 0 < low_hz < high_hz < fs_hz / 2");
  }
  if (!(o.processing_time_s >= 0.0)) fail("processing_time_s must be >= 0");
  for (double low : o.sub_band_low_hz) {
    if (!(low > 0.0 && low < o.sub_band_high_hz && o.sub_band_high_hz < o.fs_hz / 2.0)) {
      fail("every sub-band must satisfy 0 < low < sub_band_high_hz < fs_hz / 2");
    }
  }
  if (!o.sub_band_low_hz.empty() &&
      (o.sub_band_order < 1 || !(o.sub_band_ripple_db > 0.0) || !std::isfinite(o.weight_a) || !std::isfinite(o.weight_b))) {
    fail("the filter bank needs sub_band_order >= 1, sub_band_ripple_db > 0 and finite weights");
  }
  if (o.cv_folds < 2) fail("cv_folds must be >= 2");
}

// Throws unless `samples` is a usable window length for the bank (sosfiltfilt needs more samples
// than its padding).
void check_samples(int samples, const std::vector<dsp::Sos>& bank) {
  if (samples < 2) fail("a window needs at least 2 samples");
  for (const dsp::Sos& sos : bank) {
    if (samples <= dsp::sosfiltfilt_padlen(sos)) {
      fail("a window of " + std::to_string(samples) + " samples is too short for the sub-band filters (sosfiltfilt pads " +
           std::to_string(dsp::sosfiltfilt_padlen(sos)) + ")");
    }
  }
}

// The CV fold of each epoch and the fold count (see the header comment).
std::vector<int> cv_folds_of(const std::vector<Epoch>& epochs, int cv_folds, int& folds) {
  std::map<int, int> rank;  // group -> rank (sorted)
  for (const Epoch& e : epochs) rank.emplace(e.group, 0);
  int r = 0;
  for (auto& [group, value] : rank) value = r++;
  const int groups = static_cast<int>(rank.size());
  std::vector<int> fold(epochs.size());
  if (groups >= 2) {
    folds = std::min(cv_folds, groups);
    for (std::size_t i = 0; i < epochs.size(); ++i) fold[i] = rank.at(epochs[i].group) * folds / groups;
  } else {
    folds = std::min(cv_folds, static_cast<int>(epochs.size()));
    for (std::size_t i = 0; i < epochs.size(); ++i) fold[i] = static_cast<int>(i) % folds;
  }
  return fold;
}

}  // namespace

// ---- TRCA ------------------------------------------------------------------------------------

TrcaComponent trca_component(const std::vector<Eigen::MatrixXd>& trials) {
  if (trials.size() < 2) throw std::invalid_argument("trca: a class needs at least 2 trials, got " + std::to_string(trials.size()));
  const Eigen::Index channels = trials.front().rows();
  const Eigen::Index samples = trials.front().cols();
  if (channels < 2) throw std::invalid_argument("trca: at least 2 channels are needed");
  if (samples < 2) throw std::invalid_argument("trca: trials need at least 2 samples");
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(channels, samples);
  TrcaComponent c;
  c.q = Eigen::MatrixXd::Zero(channels, channels);
  for (const Eigen::MatrixXd& t : trials) {
    if (t.rows() != channels || t.cols() != samples) throw std::invalid_argument("trca: trials differ in shape");
    const Eigen::MatrixXd x = centred_rows(t);
    sum += x;
    c.q.noalias() += x * x.transpose();
  }
  // sum_{h1 != h2} X_h1 X_h2^T = (sum X)(sum X)^T - sum X X^T; symmetrised against rounding.
  c.s = sum * sum.transpose() - c.q;
  c.s = (0.5 * (c.s + c.s.transpose())).eval();
  c.q = (0.5 * (c.q + c.q.transpose())).eval();
  // Q must be positive definite for the symmetric-definite problem (Eigen does not check).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> qe(c.q, Eigen::EigenvaluesOnly);
  const double q_max = qe.eigenvalues().maxCoeff();
  if (!(q_max > 0.0) || !(qe.eigenvalues().minCoeff() > 1e-12 * q_max * static_cast<double>(channels))) {
    throw std::invalid_argument(
        "trca: the trials' covariance Q is singular (a constant or linearly dependent channel, e.g. every channel kept after CAR?)");
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(c.s, c.q, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (eig.info() != Eigen::Success) throw std::invalid_argument("trca: the generalized eigenproblem S w = lambda Q w failed");
  c.eigenvalues = eig.eigenvalues();  // ascending
  c.eigenvalue = c.eigenvalues(channels - 1);
  Eigen::VectorXd w = eig.eigenvectors().col(channels - 1);
  w /= w.norm();
  Eigen::Index big = 0;
  w.cwiseAbs().maxCoeff(&big);
  if (w(big) < 0.0) w = -w;
  c.filter = w;
  return c;
}

double pearson_correlation(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("pearson_correlation: vectors of different lengths");
  if (a.size() == 0) return 0.0;
  const Eigen::ArrayXd x = a.array() - a.mean();
  const Eigen::ArrayXd y = b.array() - b.mean();
  const double sxx = x.square().sum(), syy = y.square().sum();
  if (!(sxx > 0.0) || !(syy > 0.0)) return 0.0;
  return std::clamp((x * y).sum() / std::sqrt(sxx * syy), -1.0, 1.0);
}

// ---- the decoder ------------------------------------------------------------------------------

TrcaSsvepDecoder::TrcaSsvepDecoder() : TrcaSsvepDecoder(TrcaSsvepDecoderOptions{}) {}

TrcaSsvepDecoder::TrcaSsvepDecoder(const TrcaSsvepDecoderOptions& options) : options_(options), lda_(make_lda()) {
  check_options(options_);
  bank_ = design_bank(options_);
  samples_ = static_cast<int>(std::lround(options_.window_s * options_.fs_hz));
  check_samples(samples_, bank_);
  // PreprocessSpec's defaults (CAR, N = 3 i.e. 6th order, 1 dB ripple, 60 dB) as the CCA decoder.
  spec_ = PreprocessSpec{};
  spec_.band = {dsp::BandType::kBandpass, options_.low_hz, options_.high_hz};
  spec_.channels = options_.channels;
}

std::vector<int> TrcaSsvepDecoder::labels() const {
  std::vector<int> out;
  for (int k = 0; k <= static_cast<int>(options_.stimulus_hz.size()); ++k) out.push_back(k);
  return out;
}

double TrcaSsvepDecoder::band_weight(int n) const {
  if (n < 0 || n >= band_count()) throw std::out_of_range("trca ssvep decoder: no band " + std::to_string(n));
  if (bank_.empty()) return 1.0;
  return std::pow(static_cast<double>(n + 1), -options_.weight_a) + options_.weight_b;
}

Eigen::MatrixXd TrcaSsvepDecoder::band(const Eigen::MatrixXd& window, int n) const {
  if (n < 0 || n >= band_count()) throw std::out_of_range("trca ssvep decoder: no band " + std::to_string(n));
  if (bank_.empty()) return centred_rows(window);
  return centred_rows(dsp::sosfiltfilt_rows(bank_[static_cast<std::size_t>(n)], window));
}

std::vector<Eigen::MatrixXd> TrcaSsvepDecoder::bands_of(const Eigen::MatrixXd& window) const {
  std::vector<Eigen::MatrixXd> out;
  for (int n = 0; n < band_count(); ++n) out.push_back(band(window, n));
  return out;
}

void TrcaSsvepDecoder::check_window(const Eigen::MatrixXd& window) const {
  if (window.rows() != static_cast<Eigen::Index>(options_.channels.size()) || window.cols() != samples_) {
    fail("window must be " + std::to_string(options_.channels.size()) + " x " + std::to_string(samples_) + ", got " +
         std::to_string(window.rows()) + " x " + std::to_string(window.cols()));
  }
}

const Eigen::MatrixXd& TrcaSsvepDecoder::spatial_filters(int n) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: no spatial filters before calibrate()");
  return model_.filters.at(static_cast<std::size_t>(n));
}

const Eigen::VectorXd& TrcaSsvepDecoder::eigenvalues(int n) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: no eigenvalues before calibrate()");
  return model_.eigenvalues.at(static_cast<std::size_t>(n));
}

const Eigen::MatrixXd& TrcaSsvepDecoder::template_of(int n, int k) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: no templates before calibrate()");
  return model_.templates.at(static_cast<std::size_t>(n)).at(static_cast<std::size_t>(k - 1));
}

TrcaSsvepDecoder::Model TrcaSsvepDecoder::fit(const std::vector<std::vector<Eigen::MatrixXd>>& bands, const std::vector<Epoch>& epochs,
                                              const std::vector<std::size_t>& use) const {
  const int frequencies = static_cast<int>(options_.stimulus_hz.size());
  const auto channels = static_cast<Eigen::Index>(options_.channels.size());
  Model m;
  for (std::size_t n = 0; n < bands.size(); ++n) {
    Eigen::MatrixXd w(channels, frequencies);
    Eigen::VectorXd lambda(frequencies);
    std::vector<Eigen::MatrixXd> templates;
    for (int k = 1; k <= frequencies; ++k) {
      std::vector<Eigen::MatrixXd> trials;
      for (std::size_t i : use) {
        if (epochs[i].label == k) trials.push_back(bands[n][i]);
      }
      if (trials.size() < 2) {
        fail("class " + std::to_string(k) + " (" + std::to_string(options_.stimulus_hz[static_cast<std::size_t>(k - 1)]) +
             " Hz) has " + std::to_string(trials.size()) + " training trial(s); TRCA needs at least 2");
      }
      TrcaComponent c;
      try {
        c = trca_component(trials);
      } catch (const std::invalid_argument& e) {
        fail(std::string(e.what()) + " (class " + std::to_string(k) + ", band " + std::to_string(n + 1) + ")");
      }
      w.col(k - 1) = c.filter;
      lambda(k - 1) = c.eigenvalue;
      Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(channels, trials.front().cols());
      for (const Eigen::MatrixXd& t : trials) mean += t;
      templates.push_back(mean / static_cast<double>(trials.size()));
    }
    m.filters.push_back(std::move(w));
    m.eigenvalues.push_back(std::move(lambda));
    m.templates.push_back(std::move(templates));
  }
  return m;
}

Eigen::MatrixXd TrcaSsvepDecoder::correlations_of(const Model& m, const std::vector<Eigen::MatrixXd>& window_bands) const {
  const int frequencies = static_cast<int>(options_.stimulus_hz.size());
  Eigen::MatrixXd r(frequencies, static_cast<Eigen::Index>(window_bands.size()));
  for (std::size_t n = 0; n < window_bands.size(); ++n) {
    const Eigen::MatrixXd& x = window_bands[n];
    const Eigen::MatrixXd& w = m.filters[n];
    // Ensemble: X^T W once for every class (samples x F), compared as one long vector.
    const Eigen::MatrixXd xw = options_.ensemble ? Eigen::MatrixXd(x.transpose() * w) : Eigen::MatrixXd();
    for (int k = 0; k < frequencies; ++k) {
      const Eigen::MatrixXd& t = m.templates[n][static_cast<std::size_t>(k)];
      double value = 0.0;
      if (options_.ensemble) {
        const Eigen::MatrixXd tw = t.transpose() * w;
        value = pearson_correlation(xw.reshaped(), tw.reshaped());
      } else {
        value = pearson_correlation(x.transpose() * w.col(k), t.transpose() * w.col(k));
      }
      r(k, static_cast<Eigen::Index>(n)) = value;
    }
  }
  return r;
}

Eigen::VectorXd TrcaSsvepDecoder::weighted(const Eigen::MatrixXd& r) const {
  Eigen::VectorXd rho = Eigen::VectorXd::Zero(r.rows());
  for (Eigen::Index n = 0; n < r.cols(); ++n) rho += band_weight(static_cast<int>(n)) * r.col(n);
  return rho;
}

Eigen::MatrixXd TrcaSsvepDecoder::band_correlations(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: scores before calibrate()");
  check_window(window);
  return correlations_of(model_, bands_of(window));
}

Eigen::VectorXd TrcaSsvepDecoder::scores(const Eigen::MatrixXd& window) const { return weighted(band_correlations(window)); }

int TrcaSsvepDecoder::argmax_frequency(const Eigen::MatrixXd& window) const {
  Eigen::Index best = 0;
  scores(window).maxCoeff(&best);  // first maximum
  return static_cast<int>(best) + 1;
}

void TrcaSsvepDecoder::calibrate(const std::vector<Epoch>& epochs, kernel::RandomStream& /*rng: deterministic fit*/) {
  if (epochs.empty()) fail("no calibration epochs");
  const Eigen::Index rows = epochs.front().data.rows();
  const Eigen::Index cols = epochs.front().data.cols();
  if (rows != static_cast<Eigen::Index>(options_.channels.size())) {
    fail("epochs must have one row per decoder channel (" + std::to_string(options_.channels.size()) + "), got " + std::to_string(rows));
  }
  const int frequencies = static_cast<int>(options_.stimulus_hz.size());
  std::vector<int> count(static_cast<std::size_t>(frequencies) + 1, 0);
  for (const Epoch& e : epochs) {
    if (e.data.rows() != rows || e.data.cols() != cols) fail("calibration epochs differ in shape");
    if (e.label < 0 || e.label > frequencies) fail("labels must be 0.." + std::to_string(frequencies));
    if (!e.data.allFinite()) fail("a calibration epoch holds a non-finite value");
    ++count[static_cast<std::size_t>(e.label)];
  }
  if (count[0] == 0) fail("the rest class (label 0) must occur in the calibration epochs");
  for (int k = 1; k <= frequencies; ++k) {
    if (count[static_cast<std::size_t>(k)] < 2) {
      fail("class " + std::to_string(k) + " has " + std::to_string(count[static_cast<std::size_t>(k)]) +
           " calibration epoch(s); TRCA needs at least 2 per stimulus");
    }
  }
  const auto samples = static_cast<int>(cols);
  check_samples(samples, bank_);

  // Every epoch filtered into every band once: bands[n][i].
  std::vector<std::vector<Eigen::MatrixXd>> bands(static_cast<std::size_t>(band_count()));
  for (const Epoch& e : epochs) {
    for (int n = 0; n < band_count(); ++n) bands[static_cast<std::size_t>(n)].push_back(band(e.data, n));
  }
  auto window_bands = [&](std::size_t i) {
    std::vector<Eigen::MatrixXd> out;
    for (const auto& b : bands) out.push_back(b[i]);
    return out;
  };

  // Cross-validated scores for the LDA (see the header comment).
  int folds = 0;
  const std::vector<int> fold = cv_folds_of(epochs, options_.cv_folds, folds);
  Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), frequencies);
  for (int f = 0; f < folds; ++f) {
    std::vector<std::size_t> train;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      if (fold[i] != f && epochs[i].label > 0) train.push_back(i);
    }
    Model m;
    try {
      m = fit(bands, epochs, train);
    } catch (const std::invalid_argument& e) {
      fail(std::string(e.what()) + " in cross-validation fold " + std::to_string(f + 1) + " of " + std::to_string(folds) +
           " (use more groups, or fewer cv_folds)");
    }
    for (std::size_t i = 0; i < epochs.size(); ++i) {
      if (fold[i] == f) x.row(static_cast<Eigen::Index>(i)) = weighted(correlations_of(m, window_bands(i))).transpose();
    }
  }
  ml::Labels y;
  for (const Epoch& e : epochs) y.push_back(e.label);
  ml::Lda lda = make_lda();
  lda.fit(x, y);

  // The final TRCA model on every epoch of label > 0.
  std::vector<std::size_t> all;
  for (std::size_t i = 0; i < epochs.size(); ++i) {
    if (epochs[i].label > 0) all.push_back(i);
  }
  Model model = fit(bands, epochs, all);
  model_ = std::move(model);
  cv_scores_ = std::move(x);
  samples_ = samples;
  lda_ = std::move(lda);
}

Decision TrcaSsvepDecoder::decide(const Eigen::VectorXd& scores) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: decide() before calibrate()");
  if (scores.size() != static_cast<Eigen::Index>(options_.stimulus_hz.size())) fail("decide() needs one score per stimulus");
  const Eigen::MatrixXd values = lda_.decision_function(scores.transpose());
  const ml::Labels& classes = lda_.classes();
  if (values.cols() == 1) {
    // Two classes (one stimulus frequency): the score of classes[1], sklearn's rule.
    const double s = values(0, 0);
    return s > 0.0 ? Decision{classes[1], s} : Decision{classes[0], -s};
  }
  Eigen::Index best = 0;
  for (Eigen::Index c = 1; c < values.cols(); ++c) {
    if (values(0, c) > values(0, best)) best = c;  // first maximum, as Classifier::predict
  }
  double runner_up = -std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    if (c != best) runner_up = std::max(runner_up, values(0, c));
  }
  return {classes[static_cast<std::size_t>(best)], values(0, best) - runner_up};
}

Decision TrcaSsvepDecoder::decode(const Eigen::MatrixXd& window) const {
  if (!calibrated()) throw std::logic_error("trca ssvep decoder: decode() before calibrate()");
  if (!finite_window(window)) return rejected_window();
  return decide(scores(window));
}

nlohmann::json TrcaSsvepDecoder::to_json() const {
  const TrcaSsvepDecoderOptions& o = options_;
  nlohmann::json j;
  j["name"] = kName;
  j["options"] = {{"stimulus_hz", o.stimulus_hz},
                  {"channels", o.channels},
                  {"fs_hz", o.fs_hz},
                  {"window_s", o.window_s},
                  {"low_hz", o.low_hz},
                  {"high_hz", o.high_hz},
                  {"processing_time_s", o.processing_time_s},
                  {"sub_band_low_hz", o.sub_band_low_hz},
                  {"sub_band_high_hz", o.sub_band_high_hz},
                  {"sub_band_order", o.sub_band_order},
                  {"sub_band_ripple_db", o.sub_band_ripple_db},
                  {"weight_a", o.weight_a},
                  {"weight_b", o.weight_b},
                  {"ensemble", o.ensemble},
                  {"cv_folds", o.cv_folds}};
  j["window_samples"] = samples_;
  // The sub-band filters are a function of the options: redesigned on load. The cross-validated
  // calibration scores are a diagnostic of the fit and are not saved.
  if (calibrated()) {
    nlohmann::json bands = nlohmann::json::array();
    for (std::size_t n = 0; n < model_.filters.size(); ++n) {
      nlohmann::json templates = nlohmann::json::array();
      for (const Eigen::MatrixXd& t : model_.templates[n]) templates.push_back(ml::matrix_to_json(t));
      bands.push_back({{"spatial_filters", ml::matrix_to_json(model_.filters[n])},
                       {"eigenvalues", ml::vector_to_json(model_.eigenvalues[n])},
                       {"templates", templates}});
    }
    j["bands"] = bands;
    j["lda"] = lda_.to_json();
  } else {
    j["bands"] = nullptr;
    j["lda"] = nullptr;
  }
  return j;
}

void TrcaSsvepDecoder::load_json(const nlohmann::json& j) {
  if (j.at("name").get<std::string>() != kName) fail("JSON of another decoder");
  const nlohmann::json& o = j.at("options");
  TrcaSsvepDecoderOptions opt;
  opt.stimulus_hz = o.at("stimulus_hz").get<std::vector<double>>();
  opt.channels = o.at("channels").get<std::vector<std::string>>();
  opt.fs_hz = o.at("fs_hz").get<double>();
  opt.window_s = o.at("window_s").get<double>();
  opt.low_hz = o.at("low_hz").get<double>();
  opt.high_hz = o.at("high_hz").get<double>();
  opt.processing_time_s = o.at("processing_time_s").get<double>();
  opt.sub_band_low_hz = o.at("sub_band_low_hz").get<std::vector<double>>();
  opt.sub_band_high_hz = o.at("sub_band_high_hz").get<double>();
  opt.sub_band_order = o.at("sub_band_order").get<int>();
  opt.sub_band_ripple_db = o.at("sub_band_ripple_db").get<double>();
  opt.weight_a = o.at("weight_a").get<double>();
  opt.weight_b = o.at("weight_b").get<double>();
  opt.ensemble = o.at("ensemble").get<bool>();
  opt.cv_folds = o.at("cv_folds").get<int>();
  TrcaSsvepDecoder loaded(opt);  // validates the options
  const int samples = j.at("window_samples").get<int>();
  check_samples(samples, loaded.bank_);
  loaded.samples_ = samples;
  const nlohmann::json& bands = j.at("bands");
  const nlohmann::json& l = j.at("lda");
  if (bands.is_null() != l.is_null()) fail("a saved model needs both its TRCA bands and its LDA");
  if (!bands.is_null()) {
    const auto frequencies = static_cast<Eigen::Index>(opt.stimulus_hz.size());
    const auto channels = static_cast<Eigen::Index>(opt.channels.size());
    if (static_cast<int>(bands.size()) != loaded.band_count()) fail("the saved model has another number of bands");
    for (const nlohmann::json& b : bands) {
      Eigen::MatrixXd w = ml::matrix_from_json(b.at("spatial_filters"));
      Eigen::VectorXd lambda = ml::vector_from_json(b.at("eigenvalues"));
      if (w.rows() != channels || w.cols() != frequencies || lambda.size() != frequencies) {
        fail("the saved spatial filters do not match the channels and stimulus frequencies");
      }
      std::vector<Eigen::MatrixXd> templates;
      for (const nlohmann::json& t : b.at("templates")) {
        templates.push_back(ml::matrix_from_json(t));
        if (templates.back().rows() != channels || templates.back().cols() != samples) fail("a saved template has the wrong shape");
      }
      if (static_cast<Eigen::Index>(templates.size()) != frequencies) fail("the saved model needs one template per stimulus");
      loaded.model_.filters.push_back(std::move(w));
      loaded.model_.eigenvalues.push_back(std::move(lambda));
      loaded.model_.templates.push_back(std::move(templates));
    }
    loaded.lda_.load_json(l);
    if (loaded.lda_.n_features() != static_cast<int>(frequencies) || loaded.lda_.classes() != loaded.labels()) {
      fail("the saved LDA does not match the stimulus frequencies");
    }
  }
  *this = std::move(loaded);
}

}  // namespace bcisim::decoders
