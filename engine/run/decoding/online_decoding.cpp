#include "engine/run/decoding/online_decoding.hpp"

#include "engine/kernel/hash.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/decoding/calibration_session.hpp"
#include "engine/run/decoding/decoder_catalog.hpp"
#include "engine/scenario/scenario.hpp"

namespace bcisim::run {
namespace {

// Causal preprocessing of a whole recording (recorded channels x samples) with the decoder's
// online chain.
Eigen::MatrixXd preprocess_causal(const decoders::PreprocessSpec& spec, const CalibrationRecording& rec) {
  decoders::StreamPreprocessor pre(spec, rec.channels, rec.fs_hz);
  Eigen::MatrixXd out(pre.output_channels(), rec.data.cols());
  constexpr Eigen::Index kBlock = 4096;
  for (Eigen::Index at = 0; at < rec.data.cols(); at += kBlock) {
    const Eigen::Index n = std::min(kBlock, rec.data.cols() - at);
    pre.process(rec.data.middleCols(at, n), out.middleCols(at, n));
  }
  return out;
}

// The oracle's false-positive rate is given per independent decision window (Table V's FPR is
// per 1 s epoch). Online, a decision comes every hop on windows that overlap by window - hop, so
// the per-decision probability is the one that gives the same rate per window length:
// 1 - (1 - fpr)^(hop / window). (Drawing the per-epoch FPR at every 0.1 s hop would make false
// detections ten times as frequent as the decoder's figure says.)
double per_hop_probability(double per_window, double hop_s, double window_s) {
  return 1.0 - std::pow(1.0 - per_window, hop_s / window_s);
}

decoders::OracleOptions oracle_options(const scenario::rakshit2020::OracleTwinConfig& c, double window_s, double hop_s) {
  const double per_hop = per_hop_probability(c.false_positive_rate, hop_s, window_s);
  return decoders::OracleOptions{.accuracy = c.accuracy, .false_positive_rate = per_hop, .latency_s = c.latency};
}

// The labels a family's oracle twin decides among: SSVEP 0 (no stimulus) and one per LED (the
// links' LEDs, calibration.ssvep_frequencies, in order); MI 0 (rest), 1 (left), 2 (right); an ERP
// 0 or 1.
std::vector<int> family_labels(const scenario::Scenario& sc, scenario::rakshit2020::DecoderFamily family) {
  std::vector<int> labels{0, 1};
  if (family == scenario::rakshit2020::DecoderFamily::kSsvep) {
    for (std::size_t i = 1; i < sc.rakshit2020.calibration.ssvep_frequencies.size(); ++i) labels.push_back(static_cast<int>(i) + 1);
  } else if (family == scenario::rakshit2020::DecoderFamily::kMi) {
    labels.push_back(2);
  }
  return labels;
}

const scenario::rakshit2020::OracleTwinConfig& oracle_config(const scenario::rakshit2020::OnlineConfig& online, scenario::rakshit2020::DecoderFamily family) {
  switch (family) {
    case scenario::rakshit2020::DecoderFamily::kSsvep: return online.ssvep_oracle;
    case scenario::rakshit2020::DecoderFamily::kMi: return online.mi_oracle;
    case scenario::rakshit2020::DecoderFamily::kP300: return online.p300_oracle;
    case scenario::rakshit2020::DecoderFamily::kErrp: return online.errp_oracle;
  }
  return online.errp_oracle;
}

bool is_erp(scenario::rakshit2020::DecoderFamily family) { return family == scenario::rakshit2020::DecoderFamily::kP300 || family == scenario::rakshit2020::DecoderFamily::kErrp; }

// The ERP detector's online threshold (CalibratedDecoders::erp_threshold): scores of every
// sliding window of the calibration session that ends at a hop boundary and holds no crossing's
// first second, and their quantile at 1 - p, p the per-hop false-positive probability that gives
// online.erp_false_positive_rate per independent window.
// online.<family>_reference.
std::string reference_key(const scenario::rakshit2020::OnlineConfig& online, scenario::rakshit2020::DecoderFamily family) {
  switch (family) {
    case scenario::rakshit2020::DecoderFamily::kSsvep: return online.ssvep_reference;
    case scenario::rakshit2020::DecoderFamily::kMi: return online.mi_reference;
    case scenario::rakshit2020::DecoderFamily::kP300: return online.p300_reference;
    case scenario::rakshit2020::DecoderFamily::kErrp: return online.errp_reference;
  }
  return "";
}

double erp_operating_point(const decoders::Decoder& decoder, const CalibrationSession& session, const Eigen::MatrixXd& pre,
                           double fs_hz, const scenario::rakshit2020::OnlineConfig& online) {
  const auto window = static_cast<Eigen::Index>(std::llround(online.window * fs_hz));
  const auto hop = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::llround(online.hop * fs_hz)));
  std::vector<Eigen::Index> crossings;  // sample of each crossing
  for (const subject::Cue& c : session.cues) {
    if (c.kind == subject::CueKind::kTargetCrossing) crossings.push_back(static_cast<Eigen::Index>(std::llround(c.event.seconds() * fs_hz)));
  }
  const auto guard = static_cast<Eigen::Index>(std::llround((online.window + 1.0) * fs_hz));  // ERP over within ~1 s
  std::vector<double> scores;
  Eigen::MatrixXd w(pre.rows(), window);
  std::size_t next = 0;
  // Windows from 5 s on: the causal 0.1 Hz high-pass settles over the first seconds (the closed
  // loop's trials give it the same 5 s lead-in), and its start-up transient must not raise the
  // threshold.
  const Eigen::Index first_end = std::max(window, static_cast<Eigen::Index>(std::llround(5.0 * fs_hz)));
  for (Eigen::Index end = first_end; end <= pre.cols(); end += hop) {
    const Eigen::Index start = end - window;
    while (next < crossings.size() && crossings[next] + guard < start) ++next;
    if (next < crossings.size() && crossings[next] < end && crossings[next] + guard >= start) continue;
    w = pre.middleCols(start, window);
    scores.push_back(decoder.decode(w).score);
  }
  if (scores.empty()) throw std::runtime_error("calibration session too short for the ERP operating point (no window away from crossings)");
  std::sort(scores.begin(), scores.end());
  const double per_hop = per_hop_probability(online.erp_false_positive_rate, online.hop, online.window);
  const auto k = static_cast<std::size_t>(std::floor((1.0 - per_hop) * static_cast<double>(scores.size() - 1)));
  return scores[std::min(k, scores.size() - 1)];
}

// The evidence model of online.erp_detection: accumulate, on the same calibration session and
// sliding windows as erp_operating_point: "absent", the runs of consecutive windows away from
// every crossing (the same guard); "present", the windows that hold the whole P300 / ErrP extent
// of a crossing, 0.2-0.7 s after it (Table VI's latencies), i.e. that start 0.7 s - window
// before to 0.2 s after it.
decoders::ErpEvidenceModel erp_evidence_model(const decoders::Decoder& decoder, const CalibrationSession& session, const Eigen::MatrixXd& pre,
                                              double fs_hz, const scenario::rakshit2020::OnlineConfig& online) {
  const auto window = static_cast<Eigen::Index>(std::llround(online.window * fs_hz));
  const auto hop = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::llround(online.hop * fs_hz)));
  std::vector<Eigen::Index> crossings;
  for (const subject::Cue& c : session.cues) {
    if (c.kind == subject::CueKind::kTargetCrossing) crossings.push_back(static_cast<Eigen::Index>(std::llround(c.event.seconds() * fs_hz)));
  }
  const auto guard = static_cast<Eigen::Index>(std::llround((online.window + 1.0) * fs_hz));
  const auto erp_begin = static_cast<Eigen::Index>(std::llround(0.2 * fs_hz)), erp_end = static_cast<Eigen::Index>(std::llround(0.7 * fs_hz));
  std::vector<std::vector<double>> absent(1);
  std::vector<double> present;
  Eigen::MatrixXd w(pre.rows(), window);
  const Eigen::Index first_end = std::max(window, static_cast<Eigen::Index>(std::llround(5.0 * fs_hz)));
  for (Eigen::Index end = first_end; end <= pre.cols(); end += hop) {
    const Eigen::Index start = end - window;
    bool near = false, holds = false;
    for (Eigen::Index c : crossings) {
      near = near || (c < end && c + guard >= start);
      holds = holds || (start <= c + erp_begin && end >= c + erp_end);
    }
    if (!near && !holds) {
      w = pre.middleCols(start, window);
      absent.back().push_back(decoder.decode(w).score);
      continue;
    }
    if (!absent.back().empty()) absent.emplace_back();  // a crossing ends the run
    if (holds) {
      w = pre.middleCols(start, window);
      present.push_back(decoder.decode(w).score);
    }
  }
  if (absent.back().empty()) absent.pop_back();
  return decoders::fit_erp_evidence(absent, present, per_hop_probability(online.erp_false_positive_rate, online.hop, online.window));
}

// Whether any number in a model's JSON is NaN or infinite (nlohmann::json keeps them as numbers
// and writes them as null, so a cached model would not even read back as the one trained).
bool has_non_finite_number(const nlohmann::json& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& child : j)
      if (has_non_finite_number(child)) return true;
  return false;
}

}  // namespace


CalibratedDecoders calibrate_online_decoders(const scenario::Scenario& sc, std::uint64_t index,
                                             const std::vector<scenario::rakshit2020::DecoderFamily>& families, const std::filesystem::path& cache_dir,
                                             const CalibrationRecordingFault& fault) {
  CalibratedDecoders out;
  std::optional<CalibrationRecording> recording;  // simulated only if some family is not cached
  for (const scenario::rakshit2020::DecoderFamily family : families) {
    const std::string name(scenario::rakshit2020::to_string(family));
    const DecoderFamilyPlan plan = decoder_family_plan(sc, family);
    // online.<family>_source: reference swaps the paper's pipeline for the family's reference
    // method, strongest for its strongest method (each its own cache entry).
    const auto source = scenario::rakshit2020::decoder_source(sc.rakshit2020.online, family);
    // A family whose strongest method cannot run on this montage (xDAWN needs its electrodes)
    // uses its first reference instead (closed_loop_config.hpp, kStrongest).
    const bool strongest = source == scenario::rakshit2020::DecoderSource::kStrongest && static_cast<bool>(plan.strongest.make);
    const bool reference =
        source == scenario::rakshit2020::DecoderSource::kReference || (source == scenario::rakshit2020::DecoderSource::kStrongest && !strongest);
    // reference: the family's method named by online.<family>_reference (its first reference, the
    // one that runs on any montage, when strongest falls back).
    const NamedFactory* chosen = nullptr;
    if (reference) {
      const std::string wanted = reference_key(sc.rakshit2020.online, family);
      const bool first = source == scenario::rakshit2020::DecoderSource::kStrongest;
      for (const NamedFactory& r : plan.references) {
        if (chosen == nullptr && (first || r.key == wanted)) chosen = &r;
      }
      if (chosen == nullptr) throw std::logic_error("no reference decoder '" + wanted + "' for " + name);
    }
    const DecoderFactory& make = reference ? chosen->make : strongest ? plan.strongest.make : plan.configured;
    const bool erp = is_erp(family);
    const bool accumulate = erp && sc.rakshit2020.online.erp_detection == scenario::rakshit2020::ErpDetection::kAccumulate;
    // The model name says what the cache entry holds (the reference's key; the accumulated
    // detector adds its evidence model).
    const std::string model =
        (reference ? name + "-reference-" + chosen->key : strongest ? name + "-strongest" : name) + (accumulate ? "-accumulated" : "");
    std::unique_ptr<decoders::Decoder> decoder = make();
    const std::filesystem::path file = cache_dir.empty() ? std::filesystem::path{} : cache_file(cache_dir, sc, index, model);
    // The entry is trusted only if it was made for this very key (read_cached checks it and its
    // checksum, and reports on stderr what it refuses).
    const std::string key = file.empty() ? std::string{} : cache_key(sc, index, model);
    if (!file.empty()) {
      if (auto cached = read_cached(file, key)) {
        try {
          decoder->load_json(cached->at("model"));
          if (erp) out.erp_threshold[family] = cached->at("erp_threshold").get<double>();
          if (accumulate) out.erp_evidence[family] = decoders::ErpEvidenceModel::from_json(cached->at("erp_evidence"));
          out.from_cache[family] = true;
          out.by_family[family] = std::move(decoder);
          continue;
        } catch (const std::exception& e) {
          // Sound and for this key, yet the decoder refuses it: a decoder changed without a bump
          // of kCalibrationCacheFormat. Calibrate afresh, and say so.
          report_cache_fault(file, std::string("model does not load (") + e.what() + ")");
          decoder = make();
        }
      }
    }
    if (!recording) {
      recording = record_calibration_session(sc, index);
      if (fault) fault(index, *recording);
    }
    // Whatever this subject's session makes a decoder refuse (a singular covariance, too few
    // usable epochs) or produce (a non-finite model or operating point) is this subject's failed
    // calibration, with its reason; nothing of it is cached.
    nlohmann::json entry;
    try {
      const Eigen::MatrixXd pre = preprocess_causal(decoder->preprocess(), *recording);
      const auto epochs = calibration_epochs(recording->session, pre, recording->fs_hz, sc.rakshit2020.calibration.ssvep_frequencies,
                                             plan.epochs, sc.rakshit2020.online.window);
      const std::string stream_path = "online/calibrate/" + name;
      kernel::RandomStream rng(kernel::StreamKey{.seed = sc.seed, .subject = index, .path = stream_path});
      decoder->calibrate(epochs, rng);
      entry["model"] = decoder->to_json();
      if (erp) {
        out.erp_threshold[family] = erp_operating_point(*decoder, recording->session, pre, recording->fs_hz, sc.rakshit2020.online);
        entry["erp_threshold"] = out.erp_threshold[family];
      }
      if (accumulate) {
        out.erp_evidence[family] = erp_evidence_model(*decoder, recording->session, pre, recording->fs_hz, sc.rakshit2020.online);
        entry["erp_evidence"] = out.erp_evidence[family].to_json();
      }
    } catch (const std::exception& e) {
      throw CalibrationFailure(name + " decoder: " + e.what());
    }
    if (has_non_finite_number(entry)) throw CalibrationFailure(name + " decoder: the calibration gave a model or threshold that is not finite");
    if (!file.empty()) write_cached(file, key, entry);
    out.from_cache[family] = false;
    out.by_family[family] = std::move(decoder);
  }
  return out;
}

OnlineDecoderBank::OnlineDecoderBank(const scenario::Scenario& sc, const std::vector<scenario::rakshit2020::DecoderFamily>& families,
                                     const CalibratedDecoders* real)
    : recorded_channels_(sc.eeg.channels) {
  const double fs = static_cast<double>(sc.eeg.sampling_rate);
  window_samples_ = static_cast<std::int64_t>(std::llround(sc.rakshit2020.online.window * fs));
  hop_samples_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(sc.rakshit2020.online.hop * fs)));
  for (const scenario::rakshit2020::DecoderFamily family : families) {
    Stream s;
    if (scenario::rakshit2020::decoder_source(sc.rakshit2020.online, family) != scenario::rakshit2020::DecoderSource::kOracle) {  // real or reference: calibrated
      if (real == nullptr || !real->by_family.contains(family)) {
        throw std::logic_error("no calibrated " + std::string(scenario::rakshit2020::to_string(family)) + " decoder");
      }
      s.decoder = real->by_family.at(family).get();
      if (auto t = real->erp_threshold.find(family); t != real->erp_threshold.end()) s.erp_threshold = t->second;
      if (auto e = real->erp_evidence.find(family); e != real->erp_evidence.end()) s.evidence.emplace(e->second);
      s.preprocessor = std::make_unique<decoders::StreamPreprocessor>(s.decoder->preprocess(), recorded_channels_, fs);
      std::vector<std::string> names = s.decoder->preprocess().channels;
      // The ring holds the window plus 10 s of slack: generous against any EEG block pushed between
      // two reads, so that a block never overwrites samples of the window still to be read.
      s.ring = std::make_unique<eeg::Amplifier>(names, fs, window_samples_ + static_cast<std::int64_t>(std::llround(10.0 * fs)));
      s.window.resize(static_cast<Eigen::Index>(names.size()), window_samples_);
    } else {
      s.oracle.emplace(family_labels(sc, family), oracle_options(oracle_config(sc.rakshit2020.online, family), sc.rakshit2020.online.window, sc.rakshit2020.online.hop));
    }
    streams_.emplace(family, std::move(s));
  }
}

void OnlineDecoderBank::push(const Eigen::Ref<const Eigen::MatrixXd>& block) {
  for (auto& [family, s] : streams_) {
    if (s.decoder == nullptr) continue;  // an oracle twin reads no EEG
    if (s.scratch.cols() != block.cols()) s.scratch.resize(s.preprocessor->output_channels(), block.cols());
    s.preprocessor->process(block, s.scratch);
    s.ring->append(s.scratch);
  }
}

std::optional<OnlineDecision> OnlineDecoderBank::decide(scenario::rakshit2020::DecoderFamily family, int true_label, kernel::RandomStream& rng) {
  Stream& s = streams_.at(family);
  if (s.decoder == nullptr) return OnlineDecision{s.oracle->decide(true_label, rng), s.oracle->latency_s()};
  if (!s.ring->window(s.ring->total_samples(), window_samples_, s.window)) return std::nullopt;
  decoders::Decision d = s.decoder->decode(s.window);
  // A window with a non-finite sample is no evidence either way: it must not cross the ERP
  // threshold (which may be below 0) nor enter the accumulated evidence. The caller fails on it.
  if (d.rejected) return OnlineDecision{d, s.decoder->processing_time_s()};
  if (s.evidence) {
    // Evidence accumulates over consecutive hops only: after a pause in listening (between
    // movements) it starts again from zero.
    const std::int64_t now = s.ring->total_samples();
    if (s.last_decision_sample < 0 || now - s.last_decision_sample > hop_samples_ + hop_samples_ / 2) s.evidence->reset();
    s.last_decision_sample = now;
    d.label = s.evidence->push(d.score) ? 1 : 0;
  } else if (s.erp_threshold) {
    d.label = d.score > *s.erp_threshold ? 1 : 0;
  }
  return OnlineDecision{d, s.decoder->processing_time_s()};
}

}  // namespace bcisim::run
