#include "engine/run/ha2021/meal_detectors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/run/ha2021/detector_options.hpp"
#include "models/dsp/iir_design.hpp"
#include "engine/run/ha2021/offline_session.hpp"

namespace bcisim::run::ha2021 {
namespace {

namespace det = decoders::ha2021;
using subject::Cue;
using subject::CueKind;

// The session preprocessed causally, block by block, as online: the acquisition band-pass of
// every channel (when set), then the detector's own chain.
Eigen::MatrixXd preprocess_causal(const decoders::PreprocessSpec& spec, const OfflineRecording& rec, const std::optional<dsp::Sos>& acquisition) {
  decoders::StreamPreprocessor pre(spec, rec.channels, rec.fs_hz);
  std::optional<dsp::SosFilter> band;
  if (acquisition) band.emplace(*acquisition, static_cast<int>(rec.data.rows()));
  Eigen::MatrixXd out(pre.output_channels(), rec.data.cols());
  Eigen::MatrixXd banded;
  constexpr Eigen::Index kBlock = 4096;
  for (Eigen::Index at = 0; at < rec.data.cols(); at += kBlock) {
    const Eigen::Index n = std::min(kBlock, rec.data.cols() - at);
    if (band) {
      banded.resize(rec.data.rows(), n);
      band->process(rec.data.middleCols(at, n), banded);
      pre.process(banded, out.middleCols(at, n));
    } else {
      pre.process(rec.data.middleCols(at, n), out.middleCols(at, n));
    }
  }
  return out;
}

// Label-1 epochs of the online window's length from the onset of every cue of `kind`.
std::vector<decoders::Epoch> cue_epochs(const OfflineRecording& rec, const Eigen::MatrixXd& pre, CueKind kind, double window_s) {
  std::vector<decoders::Epoch> epochs;
  const auto length = static_cast<std::int64_t>(std::llround(window_s * rec.fs_hz));
  for (const Cue& c : rec.session.cues) {
    if (c.kind != kind) continue;
    decoders::Epoch e;
    const auto start = static_cast<std::int64_t>(std::llround(c.onset.seconds() * rec.fs_hz));
    if (!decoders::cut_epoch(pre, start, length, e.data)) continue;
    e.label = 1;
    e.group = c.repetition;
    epochs.push_back(std::move(e));
  }
  return epochs;
}

// Oracle false positives per minute of listening -> the probability per decision, one every hop.
double per_hop(double per_min, double hop_s) { return 1.0 - std::exp(-per_min / 60.0 * hop_s); }

decoders::OracleOptions oracle_options(const scenario::ha2021::OracleTwinConfig& c, double hop_s, double miss_share) {
  return decoders::OracleOptions{.accuracy = c.accuracy, .false_positive_rate = per_hop(c.false_positives, hop_s),
                                 .miss_share = miss_share, .latency_s = c.latency};
}

}  // namespace

std::optional<dsp::Sos> acquisition_band(const scenario::Scenario& sc) {
  const auto& band = sc.ha2021.online.acquisition_band;
  if (band.empty()) return std::nullopt;
  // Elliptic as the detectors' filters (N = 3, 1 dB, 60 dB; the paper gives no design).
  return dsp::design_ellip(3, 1.0, 60.0, dsp::BandSpec{dsp::BandType::kBandpass, band[0], band[1]},
                           static_cast<double>(sc.eeg.sampling_rate));
}

const char* to_string(MealDetector d) {
  switch (d) {
    case MealDetector::kBlink: return "blink";
    case MealDetector::kSsvep: return "ssvep";
    case MealDetector::kEmg: return "emg";
  }
  return "?";
}

CalibratedMealDetectors calibrate_meal_detectors(const scenario::Scenario& sc, std::uint64_t index,
                                                 const std::function<void(OfflineRecording&)>& fault) {
  OfflineRecording rec = record_offline_session(sc, index);
  if (fault) fault(rec);
  const double window_s = sc.ha2021.online.window;
  const std::optional<dsp::Sos> acquisition = acquisition_band(sc);
  kernel::RandomStream unused(kernel::StreamKey{.path = "unused"});  // the detectors draw nothing
  CalibratedMealDetectors d;
  det::BlinkDetectorOptions blink = blink_options(sc);
  blink.window_s = window_s;
  d.blink = std::make_unique<det::BlinkDetector>(blink);
  d.blink->calibrate(cue_epochs(rec, preprocess_causal(d.blink->preprocess(), rec, acquisition), CueKind::kTripleBlink, window_s), unused);
  d.ssvep = std::make_unique<det::SsvepDetector>(ssvep_options(sc, sc.ha2021.detectors.ssvep.channels, window_s));
  d.ssvep->calibrate(cue_epochs(rec, preprocess_causal(d.ssvep->preprocess(), rec, acquisition), CueKind::kGaze, window_s), unused);
  det::ChewDetectorOptions chew = chew_options(sc);
  chew.window_s = window_s;
  d.chew = std::make_unique<det::ChewDetector>(chew);
  d.chew->calibrate(cue_epochs(rec, preprocess_causal(d.chew->preprocess(), rec, acquisition), CueKind::kChew, window_s), unused);
  return d;
}

MealDetectorBank::MealDetectorBank(const scenario::Scenario& sc, const CalibratedMealDetectors* real) : real_(real) {
  const double fs_hz = static_cast<double>(sc.eeg.sampling_rate);
  window_samples_ = static_cast<std::int64_t>(std::llround(sc.ha2021.online.window * fs_hz));
  if (real_ != nullptr) {
    if (const std::optional<dsp::Sos> band = acquisition_band(sc)) acquisition_.emplace(*band, static_cast<int>(sc.eeg.channels.size()));
    const decoders::Decoder* ds[] = {real_->blink.get(), real_->ssvep.get(), real_->chew.get()};
    for (const decoders::Decoder* d : ds) {
      Stream s;
      s.preprocessor = std::make_unique<decoders::StreamPreprocessor>(d->preprocess(), sc.eeg.channels, fs_hz);
      s.buffer = Eigen::MatrixXd::Zero(s.preprocessor->output_channels(), window_samples_);
      streams_.push_back(std::move(s));
    }
    return;
  }
  const auto& o = sc.ha2021.online;
  const int leds = static_cast<int>(sc.ha2021.protocol.led_frequencies.size());
  std::vector<int> ssvep_labels{0};
  for (int i = 1; i <= leds; ++i) ssvep_labels.push_back(i);
  oracles_.emplace_back(std::vector<int>{0, 1}, oracle_options(o.blink_oracle, o.hop, 1.0));
  // The SSVEP detector always picks a LED (Section 2.1.4): an error is a wrong LED, never none.
  decoders::OracleOptions ssvep = oracle_options(o.ssvep_oracle, o.hop, 0.0);
  ssvep.false_positive_rate = 1.0;
  oracles_.emplace_back(ssvep_labels, ssvep);
  oracles_.emplace_back(std::vector<int>{0, 1}, oracle_options(o.emg_oracle, o.hop, 1.0));
}

void MealDetectorBank::push(const Eigen::Ref<const Eigen::MatrixXd>& block) {
  recorded_ += block.cols();
  if (streams_.empty()) return;
  if (acquisition_) {
    banded_.resize(block.rows(), block.cols());
    acquisition_->process(block, banded_);
  }
  for (Stream& s : streams_) {
    if (s.scratch.rows() != s.preprocessor->output_channels() || s.scratch.cols() != block.cols())
      s.scratch.resize(s.preprocessor->output_channels(), block.cols());
    if (acquisition_) {
      s.preprocessor->process(banded_, s.scratch);
    } else {
      s.preprocessor->process(block, s.scratch);
    }
    const Eigen::Index n = s.buffer.cols(), m = std::min<Eigen::Index>(block.cols(), n);
    if (m < n) s.buffer.leftCols(n - m) = s.buffer.rightCols(n - m).eval();
    s.buffer.rightCols(m) = s.scratch.rightCols(m);
  }
}

std::optional<MealDecision> MealDetectorBank::decide(MealDetector detector, int true_label, kernel::RandomStream& rng) {
  if (recorded_ < window_samples_) return std::nullopt;
  const auto i = static_cast<std::size_t>(detector);
  if (real_ == nullptr) {
    const decoders::Decision d = oracles_[i].decide(true_label, rng);
    return MealDecision{d.label, oracles_[i].latency_s()};
  }
  const Eigen::MatrixXd& w = streams_[i].buffer;
  const auto decided = [&w](const decoders::Decoder& d) {
    const decoders::Decision r = d.decode(w);
    return MealDecision{r.label, d.processing_time_s(), r.rejected};
  };
  switch (detector) {
    case MealDetector::kBlink: return decided(*real_->blink);
    case MealDetector::kSsvep: return decided(*real_->ssvep);
    case MealDetector::kEmg: return decided(*real_->chew);
  }
  return std::nullopt;
}

}  // namespace bcisim::run::ha2021
