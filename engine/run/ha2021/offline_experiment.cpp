#include "engine/run/ha2021/offline_experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/run/ha2021/detector_options.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/ha2021/offline_session.hpp"
#include "engine/run/subject_failures.hpp"
#include "engine/run/text_format.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/ml/information_transfer_rate.hpp"

namespace bcisim::run::ha2021 {
namespace {

using kernel::Time;
using nlohmann::ordered_json;
using subject::Cue;
using subject::CueKind;
namespace det = decoders::ha2021;

constexpr int kCyclesPerTrial = 5;  // one per LED (Section 2.1.2)

// The paper's figures (Section 3.1, Tables 1 and 2), printed and stored beside ours.
struct PaperCondition {
  const char* name;
  double accuracy_pct;
  double itr_bits_per_min;
};
constexpr std::array<PaperCondition, 4> kPaperTable1{{
    {"1ch_3s", 71.33, 18.46}, {"3ch_3s", 70.67, 17.47}, {"1ch_4s", 77.33, 17.26}, {"3ch_4s", 83.33, 20.41}}};
constexpr double kPaperEbAccuracyPct = 94.67, kPaperEmgAccuracyPct = 97.33;
constexpr double kPaperEbFprPerMin = 0.11, kPaperEmgFprPerMin = 0.08;  // Table 2 (the text says 0.09 for EMG)

std::int64_t sample_of(Time t, double fs_hz) { return static_cast<std::int64_t>(std::llround(t.seconds() * fs_hz)); }

// The cue's window [onset, onset + length) cut from a preprocessed recording.
bool cut(const Eigen::MatrixXd& pre, const Cue& c, double length_s, double fs_hz, Eigen::MatrixXd& out) {
  return decoders::cut_epoch(pre, sample_of(c.onset, fs_hz), static_cast<std::int64_t>(std::llround(length_s * fs_hz)), out);
}

int trial_of(const Cue& c) { return c.repetition / kCyclesPerTrial; }

struct CuedWindows {
  std::vector<const Cue*> cues;
  std::vector<decoders::Epoch> epochs;  // label 1, group = trial
};

CuedWindows cued_windows(const OfflineRecording& rec, const Eigen::MatrixXd& pre, CueKind kind, double length_s) {
  CuedWindows w;
  for (const Cue& c : rec.session.cues) {
    if (c.kind != kind) continue;
    decoders::Epoch e;
    if (!cut(pre, c, length_s, rec.fs_hz, e.data)) continue;
    e.label = 1;
    e.group = trial_of(c);
    w.cues.push_back(&c);
    w.epochs.push_back(std::move(e));
  }
  return w;
}

// Leave-one-trial-out: the detector calibrated on the other trials' windows decides each trial's.
// Returns decide(detector, window) per window, in the windows' order.
template <class Detector, class Options, class Decide>
auto leave_one_trial_out(const Options& options, const CuedWindows& w, int trials, Decide&& decide) {
  using Result = decltype(decide(std::declval<const Detector&>(), w.epochs.front().data));
  std::vector<Result> results(w.epochs.size());
  kernel::RandomStream unused(kernel::StreamKey{.path = "unused"});  // the detectors draw nothing
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<decoders::Epoch> train;
    for (const decoders::Epoch& e : w.epochs)
      if (e.group != trial) train.push_back(e);
    if (train.empty()) train = w.epochs;  // a one-trial session can only calibrate on itself
    Detector d(options);
    d.calibrate(train, unused);
    for (std::size_t i = 0; i < w.epochs.size(); ++i)
      if (w.epochs[i].group == trial) results[i] = decide(d, w.epochs[i].data);
  }
  return results;
}

// False positives: the calibrated detector slid over the session; a detecting window that
// overlaps no cued window of `kind` starts a false positive unless the previous window detected.
template <class Detect>
int false_positives(const OfflineRecording& rec, const Eigen::MatrixXd& pre, CueKind kind, double window_s, double hop_s, Detect&& detected) {
  const auto length = static_cast<std::int64_t>(std::llround(window_s * rec.fs_hz));
  const auto hop = std::max<std::int64_t>(1, std::llround(hop_s * rec.fs_hz));
  std::vector<std::pair<std::int64_t, std::int64_t>> cued;
  for (const Cue& c : rec.session.cues)
    if (c.kind == kind) cued.emplace_back(sample_of(c.onset, rec.fs_hz), sample_of(c.onset + c.duration, rec.fs_hz));
  int count = 0;
  bool previous = false;
  Eigen::MatrixXd window;
  for (std::int64_t start = 0; decoders::cut_epoch(pre, start, length, window); start += hop) {
    const std::int64_t end = start + length;
    const bool overlaps = std::any_of(cued.begin(), cued.end(), [&](const auto& c) { return start < c.second && c.first < end; });
    const bool now = !overlaps && detected(window);
    if (now && !previous) ++count;
    previous = now;
  }
  return count;
}

double percent(int hits, std::size_t n) { return n == 0 ? 0.0 : 100.0 * hits / static_cast<double>(n); }
int count_true(const std::vector<bool>& v) { return static_cast<int>(std::count(v.begin(), v.end(), true)); }

struct SsvepCondition {
  std::string name;
  std::vector<std::string> channels;
  double epoch_s = 0;
};

std::vector<SsvepCondition> ssvep_conditions(const scenario::Scenario& sc) {
  std::vector<SsvepCondition> out;
  const auto& single = sc.ha2021.offline.ssvep_single_channel;
  const auto& multi = sc.ha2021.detectors.ssvep.channels;
  for (const double epoch_s : sc.ha2021.offline.ssvep_epochs) {
    const std::string e = format_double("%g", epoch_s) + "s";
    out.push_back({std::to_string(single.size()) + "ch_" + e, single, epoch_s});
    if (multi != single) out.push_back({std::to_string(multi.size()) + "ch_" + e, multi, epoch_s});
  }
  return out;
}

// One subject's figures, and its rows of trials.csv.
struct SubjectFigures {
  double eb_accuracy_pct = 0, emg_accuracy_pct = 0;
  int eb_false = 0, emg_false = 0;
  int eb_from_cwt = 0;
  double minutes = 0;
  std::map<std::string, double> ssvep_accuracy_pct;                        // condition -> %
  std::map<std::string, std::map<std::string, double>> reference_accuracy;  // method -> condition -> %
  int spontaneous_blinks = 0;
  std::string csv_rows;
};

// A recording with a NaN or an infinity is refused (issue 17): the zero-phase filters would
// spread it over the whole channel, and the detectors' thresholds compare false with it, so the
// subject would get figures (no detection anywhere) from a recording that holds no signal.
void refuse_non_finite(const OfflineRecording& rec) {
  for (Eigen::Index c = 0; c < rec.data.rows(); ++c) {
    for (Eigen::Index t = 0; t < rec.data.cols(); ++t) {
      if (!std::isfinite(rec.data(c, t))) {
        const std::string channel = static_cast<std::size_t>(c) < rec.channels.size() ? rec.channels[static_cast<std::size_t>(c)] : std::to_string(c);
        throw std::invalid_argument("non-finite EEG in the recording (channel " + channel + ", sample " + std::to_string(t) + ")");
      }
    }
  }
}

SubjectFigures evaluate_subject(const scenario::Scenario& sc, std::uint64_t index, const OfflineRecordingFault& fault) {
  SubjectFigures f;
  OfflineRecording rec = record_offline_session(sc, index);
  if (fault) fault(index, rec);
  refuse_non_finite(rec);
  const int trials = static_cast<int>(sc.ha2021.protocol.trials);
  f.minutes = rec.session.end.seconds() / 60.0;
  f.spontaneous_blinks = rec.session.spontaneous_blinks;

  // ---- EB ----------------------------------------------------------------------------------
  const det::BlinkDetectorOptions blink = blink_options(sc);
  const det::BlinkDetector blink_spec(blink);
  const Eigen::MatrixXd fpz = decoders::preprocess_offline(blink_spec.preprocess(), rec.data, rec.channels, rec.fs_hz);
  const CuedWindows blink_windows = cued_windows(rec, fpz, CueKind::kTripleBlink, blink.window_s);
  const std::vector<det::BlinkDetection> blink_decisions = leave_one_trial_out<det::BlinkDetector>(
      blink, blink_windows, trials, [](const det::BlinkDetector& d, const Eigen::MatrixXd& x) { return d.detect(x); });
  std::vector<bool> blinks, blink_from_cwt;
  for (const det::BlinkDetection& r : blink_decisions) {
    blinks.push_back(r.detected);
    blink_from_cwt.push_back(r.detected && r.from_cwt);
  }
  f.eb_accuracy_pct = percent(count_true(blinks), blinks.size());
  f.eb_from_cwt = count_true(blink_from_cwt);
  det::BlinkDetector blink_all(blink);
  kernel::RandomStream unused(kernel::StreamKey{.path = "unused"});
  blink_all.calibrate(blink_windows.epochs, unused);
  f.eb_false = false_positives(rec, fpz, CueKind::kTripleBlink, blink.window_s, sc.ha2021.offline.fpr_hop,
                               [&](const Eigen::MatrixXd& x) { return blink_all.detect(x).detected; });

  // ---- EMG ---------------------------------------------------------------------------------
  const det::ChewDetectorOptions chew = chew_options(sc);
  const det::ChewDetector chew_spec(chew);
  const Eigen::MatrixXd temporal = decoders::preprocess_offline(chew_spec.preprocess(), rec.data, rec.channels, rec.fs_hz);
  const CuedWindows chew_windows = cued_windows(rec, temporal, CueKind::kChew, chew.window_s);
  const std::vector<char> chew_decisions = leave_one_trial_out<det::ChewDetector>(
      chew, chew_windows, trials, [](const det::ChewDetector& d, const Eigen::MatrixXd& x) { return static_cast<char>(d.detect(x).detected); });
  const std::vector<bool> chews(chew_decisions.begin(), chew_decisions.end());
  f.emg_accuracy_pct = percent(count_true(chews), chews.size());
  det::ChewDetector chew_all(chew);
  chew_all.calibrate(chew_windows.epochs, unused);
  f.emg_false = false_positives(rec, temporal, CueKind::kChew, chew.window_s, sc.ha2021.offline.fpr_hop,
                                [&](const Eigen::MatrixXd& x) { return chew_all.detect(x).detected; });

  // ---- SSVEP (training-free: calibrate() only adopts the window) -------------------------
  std::map<std::string, std::vector<int>> chosen;  // condition -> target per gaze window
  std::vector<int> truth;
  for (const SsvepCondition& cond : ssvep_conditions(sc)) {
    const det::SsvepDetector detector(ssvep_options(sc, cond.channels, cond.epoch_s));
    const Eigen::MatrixXd occipital = decoders::preprocess_offline(detector.preprocess(), rec.data, rec.channels, rec.fs_hz);
    const CuedWindows gazes = cued_windows(rec, occipital, CueKind::kGaze, cond.epoch_s);
    int hits = 0;
    std::map<std::string, int> reference_hits;
    std::vector<int>& picks = chosen[cond.name];
    for (std::size_t i = 0; i < gazes.epochs.size(); ++i) {
      const int target = gazes.cues[i]->target;
      const int pick = detector.detect(gazes.epochs[i].data).target;
      picks.push_back(pick);
      hits += pick == target;
      const det::SsvepScores s = detector.scores(gazes.epochs[i].data);
      for (const auto& [name, v] : std::array<std::pair<const char*, const Eigen::VectorXd*>, 2>{{{"msi", &s.msi}, {"cca", &s.cca}}}) {
        Eigen::Index best = 0;
        v->maxCoeff(&best);
        reference_hits[name] += static_cast<int>(best) + 1 == target;
      }
      if (truth.size() < gazes.epochs.size()) truth.push_back(target);
    }
    f.ssvep_accuracy_pct[cond.name] = percent(hits, gazes.epochs.size());
    for (const auto& [name, h] : reference_hits) f.reference_accuracy[name][cond.name] = percent(h, gazes.epochs.size());
  }

  // trials.csv: one row per cycle.
  for (std::size_t i = 0; i < truth.size(); ++i) {
    f.csv_rows += std::to_string(index) + "," + std::to_string(i) + "," + std::to_string(truth[i]) + "," +
                  (i < blinks.size() ? (blinks[i] ? "1" : "0") : "") + "," + (i < blink_from_cwt.size() ? (blink_from_cwt[i] ? "1" : "0") : "") +
                  "," + (i < chews.size() ? (chews[i] ? "1" : "0") : "");
    for (const auto& [name, picks] : chosen) {
      f.csv_rows += ',';  // appended apart: GCC 12's false -Wrestrict on "," + std::string (PR105651)
      f.csv_rows += std::to_string(picks[i]);
    }
    f.csv_rows += '\n';
  }
  return f;
}

// The values of the subjects that were evaluated (the means' input).
std::vector<double> present(const std::vector<std::optional<double>>& v) {
  std::vector<double> out;
  for (const std::optional<double>& x : v)
    if (x) out.push_back(*x);
  return out;
}

// A figure of the summary: the number as `format`, or "none" when no subject was evaluated.
std::string text_of(const ordered_json& v, const char* format) { return v.is_number() ? format_double(format, v.get<double>()) : "none"; }

}  // namespace

ExperimentOutput run_offline_evaluation(const scenario::Scenario& sc, const Progress& progress) { return run_offline_evaluation(sc, progress, {}); }

ExperimentOutput run_offline_evaluation(const scenario::Scenario& sc, const Progress& progress, const OfflineRecordingFault& fault) {
  ExperimentOutput out;
  const int n_targets = static_cast<int>(sc.ha2021.protocol.led_frequencies.size());
  // Each subject on its own (its session and streams are keyed by the subject), on
  // worker_threads() threads, into its own slot (engine/run/parallel.hpp). A subject whose
  // evaluation throws leaves its slot empty and its failure in its own slot (issue 17): nothing
  // of what it computed before the throw reaches the figures below.
  struct SubjectSlot {
    std::optional<SubjectFigures> figures;
    std::optional<SubjectFailure> failure;
  };
  std::vector<SubjectSlot> subjects(static_cast<std::size_t>(sc.subjects.count));
  parallel_for(
      subjects.size(),
      [&](std::size_t i) {
        const auto index = static_cast<std::uint64_t>(sc.subjects.first + static_cast<std::int64_t>(i));
        try {
          subjects[i].figures = evaluate_subject(sc, index, fault);
        } catch (...) {
          subjects[i].figures.reset();
          subjects[i].failure = SubjectFailure{index, current_failure_reason()};
        }
      },
      progress, "subjects evaluated");
  std::vector<SubjectFailure> failures;
  for (const SubjectSlot& s : subjects)
    if (s.failure) failures.push_back(*s.failure);
  // One figure per subject, empty where the subject failed.
  const auto per = [&](auto&& value) {
    std::vector<std::optional<double>> v;
    for (const SubjectSlot& s : subjects) v.push_back(s.figures ? std::optional<double>(value(*s.figures)) : std::nullopt);
    return v;
  };

  const auto eb_acc = per([](const SubjectFigures& f) { return f.eb_accuracy_pct; });
  const auto emg_acc = per([](const SubjectFigures& f) { return f.emg_accuracy_pct; });
  const auto eb_fpr = per([](const SubjectFigures& f) { return f.eb_false / f.minutes; });
  const auto emg_fpr = per([](const SubjectFigures& f) { return f.emg_false / f.minutes; });
  ordered_json& m = out.metrics;
  m["scenario"] = sc.name;
  m["experiment"] = "ha2021/offline";
  m["seed"] = sc.seed;
  m["subjects"] = sc.subjects.count;
  if (!failures.empty()) m["subjects_failed"] = failures_json(failures);
  m["sampling_rate_hz"] = sc.eeg.sampling_rate;
  // The session's length, from the first subject evaluated (null when none was).
  m["session_min"] = sc.subjects.count == 0 ? ordered_json(0.0) : ordered_json(nullptr);
  for (const SubjectSlot& s : subjects) {
    if (!s.figures) continue;
    m["session_min"] = s.figures->minutes;
    break;
  }
  int from_cwt = 0, spontaneous = 0;
  for (const SubjectSlot& s : subjects) {
    if (!s.figures) continue;
    from_cwt += s.figures->eb_from_cwt;
    spontaneous += s.figures->spontaneous_blinks;
  }
  m["eb"] = {{"accuracy_pct", mean_or_null(present(eb_acc))},  {"per_subject_accuracy_pct", per_subject_or_null(eb_acc)},
             {"fpr_per_min", mean_or_null(present(eb_fpr))},   {"per_subject_fpr_per_min", per_subject_or_null(eb_fpr)},
             {"found_by_cwt_fallback", from_cwt},               {"spontaneous_blinks", spontaneous},
             {"paper", {{"accuracy_pct", kPaperEbAccuracyPct}, {"fpr_per_min", kPaperEbFprPerMin}}}};
  m["emg"] = {{"accuracy_pct", mean_or_null(present(emg_acc))}, {"per_subject_accuracy_pct", per_subject_or_null(emg_acc)},
              {"fpr_per_min", mean_or_null(present(emg_fpr))},  {"per_subject_fpr_per_min", per_subject_or_null(emg_fpr)},
              {"paper", {{"accuracy_pct", kPaperEmgAccuracyPct}, {"fpr_per_min", kPaperEmgFprPerMin}}}};

  ordered_json conditions = ordered_json::object();
  ordered_json reference = ordered_json::object();
  std::string table;
  for (const SsvepCondition& cond : ssvep_conditions(sc)) {
    const auto acc = per([&](const SubjectFigures& f) { return f.ssvep_accuracy_pct.at(cond.name); });
    const auto itr = per([&](const SubjectFigures& f) {
      return ml::wolpaw_itr_bits_per_min(n_targets, f.ssvep_accuracy_pct.at(cond.name) / 100.0, cond.epoch_s);
    });
    ordered_json c = {{"channels", cond.channels},
                      {"epoch_s", cond.epoch_s},
                      {"accuracy_pct", mean_or_null(present(acc))},
                      {"itr_bits_per_min", mean_or_null(present(itr))},
                      {"per_subject_accuracy_pct", per_subject_or_null(acc)},
                      {"per_subject_itr_bits_per_min", per_subject_or_null(itr)}};
    std::string paper_text = "";
    for (const PaperCondition& p : kPaperTable1) {
      if (cond.name == p.name) {
        c["paper"] = {{"accuracy_pct", p.accuracy_pct}, {"itr_bits_per_min", p.itr_bits_per_min}};
        paper_text = " (paper " + format_double("%.2f", p.accuracy_pct) + " %, " + format_double("%.2f", p.itr_bits_per_min) + ")";
      }
    }
    table += "  SSVEP " + cond.name + ": " + text_of(c["accuracy_pct"], "%.2f") + " %, ITR " + text_of(c["itr_bits_per_min"], "%.2f") + " bit/min" +
             paper_text;
    for (const char* method : {"msi", "cca"}) {
      const auto r = per([&](const SubjectFigures& f) { return f.reference_accuracy.at(method).at(cond.name); });
      reference[method][cond.name] = {{"accuracy_pct", mean_or_null(present(r))}, {"per_subject_accuracy_pct", per_subject_or_null(r)}};
      table += std::string("; ") + method + " " + text_of(reference[method][cond.name]["accuracy_pct"], "%.2f") + " %";
    }
    table += "\n";
    conditions[cond.name] = std::move(c);
  }
  // The headline SSVEP figures: the detector's channels at the longest epoch (the paper's choice, 3 channels, 4 s).
  const std::vector<SsvepCondition> all = ssvep_conditions(sc);
  const SsvepCondition* headline = nullptr;
  for (const SsvepCondition& cond : all)
    if (cond.channels == sc.ha2021.detectors.ssvep.channels && (headline == nullptr || cond.epoch_s > headline->epoch_s)) headline = &cond;
  if (headline == nullptr) headline = &all.back();
  m["ssvep"] = {{"method", sc.ha2021.detectors.ssvep.method},
                {"headline_condition", headline->name},
                {"accuracy_pct", conditions[headline->name]["accuracy_pct"]},
                {"itr_bits_per_min", conditions[headline->name]["itr_bits_per_min"]},
                {"conditions", conditions},
                {"reference", reference}};

  out.trials_csv = "subject,cycle,target,eb_detected,eb_by_cwt,emg_detected";
  for (const SsvepCondition& cond : all) out.trials_csv += ",ssvep_" + cond.name;
  out.trials_csv += "\n";
  for (const SubjectSlot& s : subjects)
    if (s.figures) out.trials_csv += s.figures->csv_rows;
  record_failures(out.events, kernel::Time{}, failures);

  out.summary = sc.name + " (ha2021/offline), seed " + std::to_string(sc.seed) + ": " +
                count_of(static_cast<std::size_t>(sc.subjects.count), "subject", "subjects") + ", " +
                text_of(m["session_min"], "%.1f") + " min sessions at " + std::to_string(sc.eeg.sampling_rate) + " Hz\n" +
                "  EB:  " + text_of(m["eb"]["accuracy_pct"], "%.2f") + " % (paper 94.67), FPR " + text_of(m["eb"]["fpr_per_min"], "%.2f") +
                "/min (paper 0.11); " + std::to_string(from_cwt) + " found by the CWT fallback\n" +
                "  EMG: " + text_of(m["emg"]["accuracy_pct"], "%.2f") + " % (paper 97.33), FPR " + text_of(m["emg"]["fpr_per_min"], "%.2f") +
                "/min (paper 0.08)\n" + table + failures_text(failures);
  return out;
}

}  // namespace bcisim::run::ha2021
