#include "engine/run/realism/realism_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/kernel/random.hpp"
#include "engine/run/csv.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/realism/benchmark_sessions.hpp"
#include "engine/run/subject_failures.hpp"
#include "engine/run/text_format.hpp"
#include "models/decoders/cca_ssvep_decoder.hpp"
#include "models/decoders/csp.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/decoders/riemannian_decoder.hpp"
#include "models/decoders/trca_ssvep_decoder.hpp"
#include "models/decoders/xdawn_covariance_decoder.hpp"
#include "models/decoders/xdawn_erp_decoder.hpp"
#include "models/ml/classification_metrics.hpp"
#include "models/ml/data_split.hpp"
#include "models/ml/lda.hpp"

namespace bcisim::run::realism {
namespace {

using nlohmann::ordered_json;

// One figure of one method under one condition, per subject (empty where the subject's session
// failed, issue 17).
struct Figure {
  std::string benchmark, method, metric;
  double condition = 0;  // SSVEP window, s; 0 otherwise
  std::vector<std::optional<double>> per_subject;
};

class Figures {
 public:
  // A session's figures: one value appended per figure.
  void add(const std::string& benchmark, const std::string& method, double condition, const std::string& metric, double value) {
    find_or_add(benchmark, method, condition, metric).per_subject.emplace_back(value);
  }
  // The merged figures: one entry per subject, empty until the subject's value is set.
  void declare(const std::string& benchmark, const std::string& method, double condition, const std::string& metric, std::size_t subjects) {
    find_or_add(benchmark, method, condition, metric).per_subject.resize(subjects);
  }
  void set(const Figure& key, std::size_t subjects, std::size_t subject, std::optional<double> value) {
    Figure& f = find_or_add(key.benchmark, key.method, key.condition, key.metric);
    f.per_subject.resize(subjects);
    f.per_subject.at(subject) = value;
  }
  const std::vector<Figure>& all() const { return figures_; }

 private:
  Figure& find_or_add(const std::string& benchmark, const std::string& method, double condition, const std::string& metric) {
    for (Figure& f : figures_) {
      if (f.benchmark == benchmark && f.method == method && f.condition == condition && f.metric == metric) return f;
    }
    figures_.push_back({benchmark, method, metric, condition, {}});
    return figures_.back();
  }
  std::vector<Figure> figures_;  // in the order first added
};

// The SSVEP methods' names, as evaluate_ssvep adds them (and declare_figures declares them).
constexpr const char* kCca = "CCA";
constexpr const char* kFbcca = "FBCCA";
constexpr const char* kTrca = "TRCA (ensemble)";

// The statistics of the subjects evaluated (n of them; all 0 when n is 0).
struct Stats {
  double mean = 0, sd = 0, min = 0, max = 0;
  std::size_t n = 0;
};
Stats stats_of(const std::vector<std::optional<double>>& values) {
  Stats s;
  std::vector<double> v;
  for (const std::optional<double>& x : values)
    if (x) v.push_back(*x);
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  return s;
}

// The evaluation's preprocessing: the protocol's band, zero-phase, no re-referencing.
decoders::PreprocessSpec benchmark_spec(const BenchmarkProtocol& p) {
  decoders::PreprocessSpec spec;
  spec.common_average_reference = false;
  spec.band = dsp::BandSpec{.type = dsp::BandType::kBandpass, .f1_hz = p.band_low_hz, .f2_hz = p.band_high_hz};
  spec.channels = p.channels;
  return spec;
}

std::vector<decoders::Epoch> cut_epochs(const BenchmarkSession& s, const Eigen::MatrixXd& pre, double start_s, double length_s) {
  const double fs = static_cast<double>(s.protocol.fs_hz);
  const auto length = static_cast<std::int64_t>(std::llround(length_s * fs));
  std::vector<decoders::Epoch> epochs;
  for (const LabelledOnset& t : s.trials) {
    decoders::Epoch e;
    const auto first = static_cast<std::int64_t>(std::llround((t.onset.seconds() + start_s) * fs));
    if (!decoders::cut_epoch(pre, first, length, e.data)) throw std::logic_error("a realism epoch outside its recording");
    e.label = t.label;
    e.group = t.group;
    epochs.push_back(std::move(e));
  }
  return epochs;
}

// ---- SSVEP: training-free CCA and FBCCA against window length -------------------------------

decoders::CcaSsvepDecoderOptions cca_options(const BenchmarkProtocol& p, double window_s) {
  decoders::CcaSsvepDecoderOptions o;
  o.stimulus_hz = p.ssvep_frequencies_hz;
  o.harmonics = 3;
  o.fs_hz = static_cast<double>(p.fs_hz);
  o.window_s = window_s;
  o.channels = p.channels;
  o.low_hz = p.band_low_hz;
  o.high_hz = p.band_high_hz;
  return o;
}

decoders::CcaSsvepDecoderOptions fbcca_options_for(const BenchmarkProtocol& p, double window_s) {
  decoders::CcaSsvepDecoderOptions o = decoders::fbcca_options(cca_options(p, window_s));
  if (p.ssvep_frequencies_hz.front() >= 8.0) {
    // Chen et al. 2015's own sub-bands for stimuli from 8 Hz: [8n, 88] Hz, n = 1..5.
    o.sub_band_low_hz = {8.0, 16.0, 24.0, 32.0, 40.0};
    o.sub_band_high_hz = 88.0;
  }
  return o;
}

decoders::TrcaSsvepDecoderOptions trca_options(const BenchmarkProtocol& p, double window_s) {
  const decoders::CcaSsvepDecoderOptions fb = fbcca_options_for(p, window_s);
  decoders::TrcaSsvepDecoderOptions o;
  o.stimulus_hz = fb.stimulus_hz;
  o.channels = fb.channels;
  o.fs_hz = fb.fs_hz;
  o.window_s = window_s;
  o.low_hz = fb.low_hz;
  o.high_hz = fb.high_hz;
  o.sub_band_low_hz = fb.sub_band_low_hz;
  o.sub_band_high_hz = fb.sub_band_high_hz;
  return o;
}

// Ensemble TRCA (Nakanishi et al. 2018) with the filter bank, leave one repetition out: trained on
// every other repetition's gaze and rest trials, its argmax over the held-out gaze trials.
double trca_accuracy(const std::vector<decoders::Epoch>& epochs, const BenchmarkProtocol& p, double window_s, std::int64_t repetitions,
                     kernel::RandomStream& rng) {
  int right = 0, total = 0;
  for (std::int64_t r = 0; r < repetitions; ++r) {
    std::vector<decoders::Epoch> train;
    for (const decoders::Epoch& e : epochs) {
      if (e.group != r) train.push_back(e);
    }
    decoders::TrcaSsvepDecoder trca(trca_options(p, window_s));
    trca.calibrate(train, rng);
    for (const decoders::Epoch& e : epochs) {
      if (e.group != r || e.label == 0) continue;
      right += trca.argmax_frequency(e.data) == e.label ? 1 : 0;
      ++total;
    }
  }
  return 100.0 * right / static_cast<double>(total);
}

void evaluate_ssvep(const BenchmarkSession& s, const scenario::realism::SsvepBenchmarkConfig& c, const scenario::Scenario& sc,
                    std::uint64_t subject, Figures& figures) {
  const std::string key(to_string(s.protocol.benchmark));
  const Eigen::MatrixXd pre = decoders::preprocess_offline(benchmark_spec(s.protocol), s.data, s.protocol.channels,
                                                           static_cast<double>(s.protocol.fs_hz));
  for (double w : c.windows) {
    const std::vector<decoders::Epoch> epochs = cut_epochs(s, pre, c.window_start, w);
    const decoders::CcaSsvepDecoder cca(cca_options(s.protocol, w));
    const decoders::CcaSsvepDecoder fbcca(fbcca_options_for(s.protocol, w));
    int cca_right = 0, fbcca_right = 0, gazes = 0;
    for (const decoders::Epoch& e : epochs) {
      if (e.label == 0) continue;  // CCA's figure is over the gaze trials (the classes without rest)
      cca_right += cca.argmax_frequency(e.data) == e.label ? 1 : 0;
      fbcca_right += fbcca.argmax_frequency(e.data) == e.label ? 1 : 0;
      ++gazes;
    }
    const double n = static_cast<double>(gazes);
    figures.add(key, kCca, w, "accuracy_pct", 100.0 * cca_right / n);
    figures.add(key, kFbcca, w, "accuracy_pct", 100.0 * fbcca_right / n);
    kernel::RandomStream rng(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "realism/" + key + "/trca"});
    figures.add(key, kTrca, w, "accuracy_pct", trca_accuracy(epochs, s.protocol, w, c.trials_per_class, rng));
  }
}

// ---- MI and P300: stratified k-fold, ROC-AUC and accuracy -------------------------------------

// A method: fitted on the training epochs, it gives each test epoch a score towards label 1 and
// a decision.
struct Scored {
  double score = 0;
  int label = 0;
};
using Method = std::function<std::vector<Scored>(const std::vector<decoders::Epoch>& train, const std::vector<decoders::Epoch>& test,
                                                 kernel::RandomStream& rng)>;

// A bcisim decoder as a method: decode()'s score is positive for the chosen class (decoder.hpp),
// so the score towards label 1 is +|score| when it chose 1 and -|score| otherwise.
template <class D, class O>
Method decoder_method(O options) {
  return [options](const std::vector<decoders::Epoch>& train, const std::vector<decoders::Epoch>& test, kernel::RandomStream& rng) {
    D decoder(options);
    decoder.calibrate(train, rng);
    std::vector<Scored> out;
    for (const decoders::Epoch& e : test) {
      const decoders::Decision d = decoder.decode(e.data);
      out.push_back({d.label == 1 ? std::abs(d.score) : -std::abs(d.score), d.label});
    }
    return out;
  };
}

// CSP + LDA as MOABB's pipeline: 8 CSP filters (4 pairs), log-power features, LDA (svd solver).
std::vector<Scored> csp_lda(const std::vector<decoders::Epoch>& train, const std::vector<decoders::Epoch>& test, kernel::RandomStream&) {
  std::vector<Eigen::MatrixXd> a, b;
  for (const decoders::Epoch& e : train) (e.label == 0 ? a : b).push_back(e.data);
  decoders::Csp csp;
  csp.fit(a, b, 4);
  auto features = [&](const std::vector<decoders::Epoch>& epochs) {
    Eigen::MatrixXd x(static_cast<Eigen::Index>(epochs.size()), 8);
    for (std::size_t i = 0; i < epochs.size(); ++i) x.row(static_cast<Eigen::Index>(i)) = csp.features(epochs[i].data).transpose();
    return x;
  };
  ml::Labels y;
  for (const decoders::Epoch& e : train) y.push_back(e.label);
  ml::Lda lda;
  lda.fit(features(train), y);
  const Eigen::MatrixXd xt = features(test);
  const Eigen::MatrixXd score = lda.decision_function(xt);
  const ml::Labels predicted = lda.predict(xt);
  std::vector<Scored> out;
  for (Eigen::Index i = 0; i < xt.rows(); ++i) out.push_back({score(i, 0), predicted[static_cast<std::size_t>(i)]});
  return out;
}

struct NamedMethod {
  std::string name;
  Method run;
};

std::vector<NamedMethod> mi_methods(const BenchmarkProtocol& p) {
  std::vector<NamedMethod> m;
  m.push_back({"CSP + LDA", csp_lda});
  for (const auto& [name, method] : std::vector<std::pair<std::string, decoders::RiemannianMethod>>{
           {"MDM", decoders::RiemannianMethod::kMdm}, {"Tangent space + LR", decoders::RiemannianMethod::kTangentSpace}}) {
    decoders::RiemannianDecoderOptions o;
    o.method = method;
    o.covariance = ml::spd::CovarianceEstimator::kLedoitWolf;
    o.fs_hz = static_cast<double>(p.fs_hz);
    o.window_s = 4.0;
    o.channels = p.channels;
    o.low_hz = p.band_low_hz;
    o.high_hz = p.band_high_hz;
    m.push_back({name, decoder_method<decoders::RiemannianDecoder>(o)});
  }
  return m;
}

std::vector<NamedMethod> p300_methods(const BenchmarkProtocol& p) {
  std::vector<NamedMethod> m;
  decoders::XdawnErpDecoderOptions o;
  o.channels = p.channels;
  o.low_hz = p.band_low_hz;
  o.high_hz = p.band_high_hz;
  o.fs_hz = static_cast<double>(p.fs_hz);
  o.window_s = 0.8;
  o.filters = 2;        // MOABB's XDAWN + LDA: Xdawn(nfilter=2)
  o.block_samples = 5;  // 19.5 ms means at 256 Hz (MOABB vectorises the 128 Hz samples)
  m.push_back({"xDAWN + LDA", decoder_method<decoders::XdawnErpDecoder>(o)});
  // xDAWN covariances (4 filters per class, pyRiemann's default; the super-trial of both classes'
  // prototypes and the epoch; Ledoit-Wolf) to the tangent space + LR, and to MDM.
  for (const auto& [name, method] : std::vector<std::pair<std::string, decoders::XdawnCovarianceMethod>>{
           {"xDAWN cov + MDM", decoders::XdawnCovarianceMethod::kMdm}, {"xDAWN cov + TS + LR", decoders::XdawnCovarianceMethod::kTangentSpace}}) {
    decoders::XdawnCovarianceDecoderOptions x;
    x.method = method;
    x.channels = p.channels;
    x.low_hz = p.band_low_hz;
    x.high_hz = p.band_high_hz;
    x.fs_hz = static_cast<double>(p.fs_hz);
    x.window_s = 0.8;
    m.push_back({name, decoder_method<decoders::XdawnCovarianceDecoder>(x)});
  }
  return m;
}

void evaluate_folds(const BenchmarkSession& s, const std::vector<decoders::Epoch>& epochs, const std::vector<NamedMethod>& methods,
                    std::int64_t folds, const scenario::Scenario& sc, std::uint64_t subject, Figures& figures) {
  const std::string key(to_string(s.protocol.benchmark));
  ml::Labels y;
  for (const decoders::Epoch& e : epochs) y.push_back(e.label);
  // The same folds for every method (a paired comparison).
  kernel::RandomStream fold_rng(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "realism/" + key + "/folds"});
  const std::vector<ml::Split> splits = ml::stratified_k_fold(y, static_cast<int>(folds), fold_rng);
  for (const NamedMethod& m : methods) {
    kernel::RandomStream rng(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "realism/" + key + "/" + m.name});
    double auc_sum = 0;
    int right = 0, total = 0;
    for (const ml::Split& split : splits) {
      std::vector<decoders::Epoch> train, test;
      for (int i : split.train) train.push_back(epochs[static_cast<std::size_t>(i)]);
      for (int i : split.test) test.push_back(epochs[static_cast<std::size_t>(i)]);
      const std::vector<Scored> scored = m.run(train, test, rng);
      ml::Labels truth;
      std::vector<double> scores;
      for (std::size_t i = 0; i < test.size(); ++i) {
        truth.push_back(test[i].label);
        scores.push_back(scored[i].score);
        right += scored[i].label == test[i].label ? 1 : 0;
        ++total;
      }
      auc_sum += ml::roc_auc(truth, scores, 1);
    }
    figures.add(key, m.name, 0, "auc_pct", 100.0 * auc_sum / static_cast<double>(splits.size()));
    figures.add(key, m.name, 0, "accuracy_pct", 100.0 * right / static_cast<double>(total));
  }
}

// The figures a benchmark's sessions give, in the order they add them, all empty: what a benchmark
// whose every session failed reports (issue 17), so that its means are there, null.
void declare_figures(Benchmark b, const scenario::Scenario& sc, std::size_t subjects, Figures& figures) {
  const std::string key(to_string(b));
  const auto ssvep = [&](const scenario::realism::SsvepBenchmarkConfig& c) {
    for (double w : c.windows)
      for (const char* method : {kCca, kFbcca, kTrca}) figures.declare(key, method, w, "accuracy_pct", subjects);
  };
  const auto folds = [&](const std::vector<NamedMethod>& methods) {
    for (const NamedMethod& m : methods) {
      figures.declare(key, m.name, 0, "auc_pct", subjects);
      figures.declare(key, m.name, 0, "accuracy_pct", subjects);
    }
  };
  switch (b) {
    case Benchmark::kKalunga2016Ssvep: ssvep(sc.realism.kalunga2016_ssvep); break;
    case Benchmark::kHa2021Ssvep: ssvep(sc.realism.ha2021_ssvep); break;
    case Benchmark::kBnci2014001Mi: folds(mi_methods(protocol_of(b))); break;
    case Benchmark::kBnci2014009P300: folds(p300_methods(protocol_of(b))); break;
  }
}

// A session with a NaN or an infinity is refused (issue 17): the zero-phase band-pass would
// spread it over the whole channel, and a decoder would score windows that hold no signal (or
// fail deep inside, with a reason that does not say why).
void refuse_non_finite(const BenchmarkSession& s) {
  for (Eigen::Index c = 0; c < s.data.rows(); ++c) {
    for (Eigen::Index t = 0; t < s.data.cols(); ++t) {
      if (!std::isfinite(s.data(c, t))) {
        const std::string channel =
            static_cast<std::size_t>(c) < s.protocol.channels.size() ? s.protocol.channels[static_cast<std::size_t>(c)] : std::to_string(c);
        throw std::invalid_argument("non-finite EEG in the recording (channel " + channel + ", sample " + std::to_string(t) + ")");
      }
    }
  }
}

const PublishedAnchor* anchor_for(const Figure& f) {
  for (const PublishedAnchor& a : published_anchors()) {
    if (a.benchmark == f.benchmark && a.ours == f.method && a.condition == f.condition && a.metric == f.metric) return &a;
  }
  return nullptr;
}

std::string mean_verdict(const Stats& sim, const PublishedAnchor& a);

// How the simulated population stands against the published one: its mean inside the published
// range (or mean +- SD when no range is given), or outside it by how much; then its spread
// against the published one (the weakest subject against the published minimum, or the SD
// against the published SD), since a population can match a mean and still lack the weak
// performers real data always have.
std::string verdict(const Stats& sim, const PublishedAnchor& a) {
  std::string text = mean_verdict(sim, a);
  char spread[160];
  if (a.high > a.low) {
    std::snprintf(spread, sizeof spread, "; weakest subject %.1f (published %.1f)", sim.min, a.low);
    text += spread;
  } else if (a.sd > 0) {
    std::snprintf(spread, sizeof spread, "; SD %.1f (published %.1f)", sim.sd, a.sd);
    text += spread;
  }
  return text;
}

// The mean's part of verdict().
std::string mean_verdict(const Stats& sim, const PublishedAnchor& a) {
  const bool has_range = a.high > a.low;
  const double low = has_range ? a.low : a.mean - a.sd;
  const double high = has_range ? a.high : a.mean + a.sd;
  const std::string band = has_range ? "the published range" : "the published mean +- SD";
  char text[200];
  if (a.sd == 0 && !has_range) {
    std::snprintf(text, sizeof text, "%+.1f points from the published mean", sim.mean - a.mean);
  } else if (sim.mean < low) {
    std::snprintf(text, sizeof text, "%+.1f points; below %s by %.1f", sim.mean - a.mean, band.c_str(), low - sim.mean);
  } else if (sim.mean > high) {
    std::snprintf(text, sizeof text, "%+.1f points; above %s by %.1f", sim.mean - a.mean, band.c_str(), sim.mean - high);
  } else {
    std::snprintf(text, sizeof text, "%+.1f points; within %s", sim.mean - a.mean, band.c_str());
  }
  return text;
}

std::string published_text(const PublishedAnchor& a) {
  std::string t = format_double("%.1f", a.mean);
  if (a.sd > 0) t += " +- " + format_double("%.1f", a.sd);
  if (a.high > a.low) t += " (" + format_double("%.1f", a.low) + "-" + format_double("%.1f", a.high) + ")";
  return t;
}

}  // namespace

const std::vector<PublishedAnchor>& published_anchors() {
  // REFERENCE.md, "Real-data anchors for realism"; MOABB's figures from its results tables
  // (results/within_session_*.csv of github.com/NeuroTechX/moabb, docs/source/paper_results.rst:
  // within-session 5-fold ROC-AUC, mean +- SD over subjects and sessions).
  static const std::vector<PublishedAnchor> kAnchors = {
      {"kalunga2016_ssvep", "CCA, 3 classes", "CCA", 4.0, "accuracy_pct", 87.5, 0.0, 45.8, 100.0, "Kalunga et al. 2016"},
      {"kalunga2016_ssvep", "online Riemannian classifier, 3 classes", "", 1.0, "accuracy_pct", 66.3, 0, 0, 0, "Kalunga et al. 2016"},
      {"kalunga2016_ssvep", "online Riemannian classifier, 3 classes", "", 2.0, "accuracy_pct", 83.3, 0, 0, 0, "Kalunga et al. 2016"},
      {"kalunga2016_ssvep", "online Riemannian classifier, 3 classes", "", 3.0, "accuracy_pct", 88.7, 0, 0, 0, "Kalunga et al. 2016"},
      {"kalunga2016_ssvep", "online Riemannian classifier, 3 classes", "", 4.0, "accuracy_pct", 89.7, 0, 0, 0, "Kalunga et al. 2016"},
      {"ha2021_ssvep", "EMSI, O1/Oz/O2", "CCA", 3.0, "accuracy_pct", 70.67, 0.0, 60.0, 76.67, "Ha et al. 2021 Table 1"},
      {"ha2021_ssvep", "EMSI, O1/Oz/O2", "CCA", 4.0, "accuracy_pct", 83.33, 0.0, 73.33, 93.33, "Ha et al. 2021 Table 1"},
      {"bnci2014_001_mi", "CSP+LDA", "CSP + LDA", 0, "auc_pct", 82.34, 17.26, 0, 0, "MOABB, BNCI2014-001 left vs right"},
      {"bnci2014_001_mi", "MDM", "MDM", 0, "auc_pct", 81.69, 14.94, 0, 0, "MOABB, BNCI2014-001 left vs right"},
      {"bnci2014_001_mi", "TS+LR", "Tangent space + LR", 0, "auc_pct", 87.41, 12.58, 0, 0, "MOABB, BNCI2014-001 left vs right"},
      {"bnci2014_009_p300", "XDAWN+LDA", "xDAWN + LDA", 0, "auc_pct", 64.03, 3.91, 0, 0, "MOABB, BNCI2014-009"},
      {"bnci2014_009_p300", "XDAWNCov+MDM", "xDAWN cov + MDM", 0, "auc_pct", 92.04, 5.97, 0, 0, "MOABB, BNCI2014-009"},
      {"bnci2014_009_p300", "XDAWNCov+TS+SVM", "xDAWN cov + TS + LR", 0, "auc_pct", 93.43, 5.11, 0, 0, "MOABB, BNCI2014-009"},
  };
  return kAnchors;
}

ExperimentOutput run_realism_benchmarks(const scenario::Scenario& sc, const Progress& progress) { return run_realism_benchmarks(sc, progress, {}); }

ExperimentOutput run_realism_benchmarks(const scenario::Scenario& sc, const Progress& progress, const BenchmarkSessionFault& fault) {
  ExperimentOutput out;
  const auto& r = sc.realism;
  std::vector<Benchmark> benchmarks;
  if (r.kalunga2016_ssvep.enabled) benchmarks.push_back(Benchmark::kKalunga2016Ssvep);
  if (r.ha2021_ssvep.enabled) benchmarks.push_back(Benchmark::kHa2021Ssvep);
  if (r.bnci2014_001_mi.enabled) benchmarks.push_back(Benchmark::kBnci2014001Mi);
  if (r.bnci2014_009_p300.enabled) benchmarks.push_back(Benchmark::kBnci2014009P300);

  // Each (benchmark, subject) session on its own (streams keyed by both), on worker_threads()
  // threads, into its own slot; the slots are merged in (benchmark, subject) order, which gives
  // the figures, their values and the draws' counts of one session after the other. A session
  // that throws keeps only its failure (issue 17): nothing it computed before reaches the figures.
  struct SessionSlot {
    Figures figures;
    std::int64_t p300_elicited = 0, p300_missed = 0;
    std::optional<SubjectFailure> failure;
  };
  const auto subjects = static_cast<std::int64_t>(sc.subjects.count);
  std::vector<SessionSlot> slots(benchmarks.size() * static_cast<std::size_t>(subjects));
  parallel_for(
      slots.size(),
      [&](std::size_t k) {
        const Benchmark b = benchmarks[k / static_cast<std::size_t>(subjects)];
        // The population's subjects.first + position (slots and per-subject arrays are by position).
        const auto subject = static_cast<std::uint64_t>(sc.subjects.first) + static_cast<std::uint64_t>(k % static_cast<std::size_t>(subjects));
        SessionSlot& slot = slots[k];
        try {
          BenchmarkSession s = simulate_benchmark_session(sc, b, subject);
          if (fault) fault(subject, s);
          refuse_non_finite(s);
          switch (b) {
            case Benchmark::kKalunga2016Ssvep: evaluate_ssvep(s, r.kalunga2016_ssvep, sc, subject, slot.figures); break;
            case Benchmark::kHa2021Ssvep: evaluate_ssvep(s, r.ha2021_ssvep, sc, subject, slot.figures); break;
            case Benchmark::kBnci2014001Mi: {
              const Eigen::MatrixXd pre = decoders::preprocess_offline(benchmark_spec(s.protocol), s.data, s.protocol.channels,
                                                                       static_cast<double>(s.protocol.fs_hz));
              evaluate_folds(s, cut_epochs(s, pre, 0.0, 4.0), mi_methods(s.protocol), r.bnci2014_001_mi.folds, sc, subject, slot.figures);
              break;
            }
            case Benchmark::kBnci2014009P300: {
              const Eigen::MatrixXd pre = decoders::preprocess_offline(benchmark_spec(s.protocol), s.data, s.protocol.channels,
                                                                       static_cast<double>(s.protocol.fs_hz));
              evaluate_folds(s, cut_epochs(s, pre, 0.0, 0.8), p300_methods(s.protocol), r.bnci2014_009_p300.folds, sc, subject, slot.figures);
              slot.p300_elicited = s.p300_elicited;
              slot.p300_missed = s.p300_missed;
              break;
            }
          }
        } catch (...) {
          slot = SessionSlot{};
          slot.failure = SubjectFailure{subject, current_failure_reason()};
        }
      },
      progress, "benchmark sessions evaluated");
  Figures figures;
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> p300_draws;  // elicited, missed
  std::map<std::string, std::vector<SubjectFailure>> failures;               // benchmark -> its failed sessions
  const auto n_subjects = static_cast<std::size_t>(subjects);
  std::size_t failed_of_benchmark = 0;
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const Benchmark b = benchmarks[k / n_subjects];
    const std::size_t subject = k % n_subjects;
    if (subject == 0) failed_of_benchmark = 0;
    if (slots[k].failure) {
      failures[std::string(to_string(b))].push_back(*slots[k].failure);
      ++failed_of_benchmark;
    }
    for (const Figure& f : slots[k].figures.all())
      for (const std::optional<double>& v : f.per_subject) figures.set(f, n_subjects, subject, v);
    if (b == Benchmark::kBnci2014009P300) {
      auto& d = p300_draws[std::string(to_string(b))];
      d.first += slots[k].p300_elicited;
      d.second += slots[k].p300_missed;
    }
    // The benchmark's last session: when every one failed, its figures are declared, all null.
    if (subject + 1 == n_subjects && failed_of_benchmark == n_subjects) declare_figures(b, sc, n_subjects, figures);
  }

  // trials.csv: one row per subject and figure.
  std::string csv = "benchmark,method,condition_s,metric,subject,value\n";
  for (const Figure& f : figures.all()) {
    for (std::size_t i = 0; i < f.per_subject.size(); ++i) {
      if (!f.per_subject[i]) continue;  // the subject's session failed: no row
      csv += f.benchmark + "," + csv_field(f.method) + "," + format_double("%g", f.condition) + "," + f.metric + "," + std::to_string(static_cast<std::uint64_t>(sc.subjects.first) + i) + "," +
             format_double("%.6g", *f.per_subject[i]) + "\n";
    }
  }
  out.trials_csv = std::move(csv);

  // metrics.json and the summary.
  ordered_json bj = ordered_json::object();
  std::string summary = "Realism benchmarks: " + std::to_string(subjects) + " simulated subjects (eeg_synth's population, seed " +
                        std::to_string(sc.seed) + ") under the protocols of public real-data studies\n";
  char line[400];
  for (Benchmark b : benchmarks) {
    const BenchmarkProtocol p = protocol_of(b);
    const std::string key(to_string(b));
    ordered_json j;
    j["dataset"] = p.dataset;
    j["channels"] = p.channels;
    j["fs_hz"] = p.fs_hz;
    j["band_hz"] = {p.band_low_hz, p.band_high_hz};
    if (const auto it = p300_draws.find(key); it != p300_draws.end()) {
      j["p300_elicited"] = it->second.first;
      j["p300_missed"] = it->second.second;
    }
    summary += "\n" + p.dataset + " (" + key + "; " + std::to_string(p.channels.size()) + " electrodes at " + std::to_string(p.fs_hz) + " Hz)\n";
    std::snprintf(line, sizeof line, "  %-20s %5s %-8s %-28s %-40s %s\n", "method", "win s", "metric", "simulated mean +- sd (range)",
                  "published (real data)", "difference");
    summary += line;
    // figures.<method>.<condition>.<metric>: condition "window_<w>s" (SSVEP) or "all"; metric
    // accuracy_pct or auc_pct. Objects all the way, so a sweep can name any of them.
    ordered_json rows = ordered_json::object();
    for (const Figure& f : figures.all()) {
      if (f.benchmark != key) continue;
      const Stats st = stats_of(f.per_subject);
      // Over no subject (every session of the benchmark failed) the statistics are null.
      const auto stat = [&](double v) { return st.n > 0 ? ordered_json(v) : ordered_json(nullptr); };
      ordered_json fj;
      fj["mean"] = stat(st.mean);
      fj["sd"] = stat(st.sd);
      fj["min"] = stat(st.min);
      fj["max"] = stat(st.max);
      fj["per_subject"] = per_subject_or_null(f.per_subject);
      const PublishedAnchor* a = anchor_for(f);
      std::string published = "", diff = "";
      if (a != nullptr) {
        fj["published"] = {{"method", a->method}, {"mean", a->mean}, {"sd", a->sd}, {"low", a->low}, {"high", a->high}, {"source", a->source}};
        fj["difference"] = stat(st.mean - a->mean);
        fj["verdict"] = st.n > 0 ? ordered_json(verdict(st, *a)) : ordered_json(nullptr);
        published = published_text(*a) + " " + a->method;
        diff = st.n > 0 ? verdict(st, *a) : "no subject evaluated";
      }
      rows[f.method][f.condition > 0 ? "window_" + format_double("%g", f.condition) + "s" : std::string("all")][f.metric] = fj;
      const std::string sim = st.n == 0 ? std::string("none")
                                        : format_double("%.1f", st.mean) + " +- " + format_double("%.1f", st.sd) + " (" +
                                              format_double("%.1f", st.min) + "-" + format_double("%.1f", st.max) + ")";
      std::snprintf(line, sizeof line, "  %-20s %5s %-8s %-28s %-40s %s\n", f.method.c_str(),
                    f.condition > 0 ? format_double("%g", f.condition).c_str() : "", f.metric == "auc_pct" ? "AUC %" : "acc %", sim.c_str(),
                    published.c_str(), diff.c_str());
      summary += line;
    }
    j["figures"] = rows;
    // The published figures bcisim has no method for, for context.
    ordered_json context = ordered_json::array();
    for (const PublishedAnchor& a : published_anchors()) {
      if (a.benchmark != key || !a.ours.empty()) continue;
      context.push_back({{"method", a.method}, {"window_s", a.condition}, {"metric", a.metric}, {"mean", a.mean}, {"sd", a.sd}, {"source", a.source}});
      std::snprintf(line, sizeof line, "  %-20s %5s %-8s %-28s %-40s %s\n", "(published only)", a.condition > 0 ? format_double("%g", a.condition).c_str() : "",
                    a.metric == "auc_pct" ? "AUC %" : "acc %", "", (published_text(a) + " " + a.method).c_str(), a.source.c_str());
      summary += line;
    }
    j["published_context"] = context;
    std::vector<std::string> sources;
    for (const PublishedAnchor& a : published_anchors()) {
      if (a.benchmark == key && std::find(sources.begin(), sources.end(), a.source) == sources.end()) sources.push_back(a.source);
    }
    std::string cited;
    for (const std::string& s : sources) cited += (cited.empty() ? "" : "; ") + s;
    summary += "  published figures: " + cited + "\n";
    if (const auto it = failures.find(key); it != failures.end()) {
      summary += failures_text(it->second, key + ", ");
      record_failures(out.events, kernel::Time{}, it->second, key);
    }
    bj[key] = j;
  }
  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "realism/benchmarks";
  out.metrics["seed"] = sc.seed;
  out.metrics["subjects"] = subjects;
  // The failed sessions, in (benchmark, subject) order, each with its benchmark (issue 17).
  ordered_json failed = ordered_json::array();
  for (Benchmark b : benchmarks) {
    const std::string key(to_string(b));
    if (const auto it = failures.find(key); it != failures.end()) {
      for (ordered_json f : failures_json(it->second)) {
        f["benchmark"] = key;
        failed.push_back(std::move(f));
      }
    }
  }
  if (!failed.empty()) out.metrics["subjects_failed"] = std::move(failed);
  out.metrics["benchmarks"] = bj;
  out.summary = std::move(summary);
  return out;
}

}  // namespace bcisim::run::realism
