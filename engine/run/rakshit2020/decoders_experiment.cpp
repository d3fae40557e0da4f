#include "engine/run/rakshit2020/decoders_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "engine/run/csv.hpp"
#include "engine/run/decoding/calibration_session.hpp"
#include "engine/run/decoding/decoder_catalog.hpp"
#include "engine/run/decoding/decoder_evaluation.hpp"
#include "engine/run/parallel.hpp"
#include "engine/run/subject_failures.hpp"
#include "engine/run/text_format.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/ml/friedman_test.hpp"

namespace bcisim::run {
namespace {

using nlohmann::ordered_json;

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sd_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

ordered_json result_json(const EvaluationResult& r) {
  return {{"ca", r.ca_percent}, {"ca_fold_sd", r.ca_fold_sd}, {"tpr", r.tpr}, {"fpr", r.fpr}, {"kappa", r.kappa}};
}

// Accumulates one family over the subjects it was evaluated on: `subjects` lists them, and
// every vector and classifier_ca's rows follow that list. A subject whose evaluation of the
// family threw is in `failed` instead (issue 17: it is left out of every mean and of the
// Friedman test; engine/run/subject_failures.hpp).
struct FamilyTotals {
  DecoderFamilyPlan plan;
  std::vector<std::uint64_t> subjects;
  std::vector<SubjectFailure> failed;
  std::vector<double> ca, ca_sd, tpr, fpr, kappa, cv_ca;
  ordered_json per_subject = ordered_json::array();  // one entry per subject, failed ones included
  Eigen::MatrixXd classifier_ca;  // evaluated subjects x classifiers
  std::vector<std::vector<double>> variant_ca, variant_kappa;  // per variant, per subject
  std::vector<std::vector<double>> reference_ca, reference_kappa, reference_tpr, reference_fpr;  // per reference, per subject
  double time_s = 0.0;
};

// One trials.csv row per subject, decoder and evaluation.
class TrialsCsv {
 public:
  static constexpr const char* kHeader = "subject,decoder,evaluation,ca_pct,ca_fold_sd,kappa,tpr,fpr\n";
  explicit TrialsCsv(bool header = true) : text_(header ? kHeader : "") {}
  void add(std::uint64_t subject, const std::string& decoder, const std::string& evaluation, const EvaluationResult& r) {
    // The evaluation's name may hold a comma ("reference:CSP + LDA, whole window"): quoted.
    char numbers[160];
    std::snprintf(numbers, sizeof numbers, ",%.6g,%.6g,%.6g,%.6g,%.6g\n", r.ca_percent, r.ca_fold_sd, r.kappa, r.tpr, r.fpr);
    text_ += std::to_string(subject) + "," + csv_field(decoder) + "," + csv_field(evaluation) + numbers;
  }
  std::string take() { return std::move(text_); }
  void append(const std::string& rows) { text_ += rows; }

 private:
  std::string text_;
};

// Appends one subject's totals (evaluated into a fresh plan_families(sc, 1) by evaluate_subject)
// to the run's, in subject order.
void append_subject(FamilyTotals& into, FamilyTotals&& from, std::uint64_t subject) {
  const auto row = static_cast<Eigen::Index>(into.subjects.size());
  into.subjects.push_back(subject);
  for (auto [to, add] : {std::pair{&into.ca, &from.ca}, {&into.ca_sd, &from.ca_sd}, {&into.tpr, &from.tpr}, {&into.fpr, &from.fpr},
                         {&into.kappa, &from.kappa}, {&into.cv_ca, &from.cv_ca}}) {
    to->insert(to->end(), add->begin(), add->end());
  }
  for (auto& sj : from.per_subject) into.per_subject.push_back(std::move(sj));
  if (into.classifier_ca.cols() > 0) into.classifier_ca.row(row) = from.classifier_ca.row(0);
  auto append_each = [](std::vector<std::vector<double>>& to, std::vector<std::vector<double>>& add) {
    for (std::size_t k = 0; k < to.size(); ++k) to[k].insert(to[k].end(), add[k].begin(), add[k].end());
  };
  append_each(into.variant_ca, from.variant_ca);
  append_each(into.variant_kappa, from.variant_kappa);
  append_each(into.reference_ca, from.reference_ca);
  append_each(into.reference_kappa, from.reference_kappa);
  append_each(into.reference_tpr, from.reference_tpr);
  append_each(into.reference_fpr, from.reference_fpr);
}

// The scenario's families, with room for `rows` subjects in classifier_ca.
std::vector<FamilyTotals> plan_families(const scenario::Scenario& sc, Eigen::Index rows) {
  std::vector<FamilyTotals> families;
  for (const std::string& key : sc.rakshit2020.evaluation.decoders) {
    FamilyTotals t;
    t.plan = decoder_family_plan(sc, scenario::rakshit2020::decoder_family_named(key));
    t.classifier_ca = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(t.plan.classifiers.size()));
    t.variant_ca.resize(t.plan.csp_variants.size());
    t.variant_kappa.resize(t.plan.csp_variants.size());
    for (auto* v : {&t.reference_ca, &t.reference_kappa, &t.reference_tpr, &t.reference_fpr}) v->resize(t.plan.references.size());
    t.time_s = t.plan.configured()->processing_time_s();
    families.push_back(std::move(t));
  }
  return families;
}

// Whether two decoders see the same preprocessed signal.
bool same_preprocessing(const decoders::PreprocessSpec& a, const decoders::PreprocessSpec& b) {
  return a.common_average_reference == b.common_average_reference && a.band.type == b.band.type && a.band.f1_hz == b.band.f1_hz &&
         a.band.f2_hz == b.band.f2_hz && a.order_n == b.order_n && a.passband_ripple_db == b.passband_ripple_db &&
         a.stopband_attenuation_db == b.stopband_attenuation_db && a.channels == b.channels;
}

// Every evaluation of one family on one subject's calibration recording (Tables V, IV, XIV-XVI
// and the reference methods), each on its own random stream, into t (planned for one subject).
void evaluate_subject(const scenario::Scenario& sc, const CalibrationRecording& rec, std::uint64_t subject, FamilyTotals& t, TrialsCsv& csv) {
  const auto& ev = sc.rakshit2020.evaluation;
  const int repetitions = static_cast<int>(sc.rakshit2020.calibration.repetitions);
  const int instances = static_cast<int>(ev.instances);
  const auto decoder = t.plan.configured();
  const Eigen::MatrixXd pre = decoders::preprocess_offline(decoder->preprocess(), rec.data, rec.channels, rec.fs_hz);
  const std::vector<decoders::Epoch> epochs = calibration_epochs(rec.session, pre, rec.fs_hz, sc.rakshit2020.calibration.ssvep_frequencies, t.plan.epochs);
  auto stream = [&](const std::string& what) {
    return kernel::RandomStream(kernel::StreamKey{.seed = sc.seed, .subject = subject, .path = "evaluate/" + t.plan.key + "/" + what});
  };
  auto rng = stream("instances");
  const EvaluationResult main = evaluate_by_instances(t.plan.configured, epochs, instances, repetitions, rng);
  csv.add(subject, t.plan.key, "instances", main);
  ordered_json sj;
  sj["subject"] = subject;
  sj["epochs"] = epochs.size();
  const ordered_json main_json = result_json(main);
  for (const auto& [k, v] : main_json.items()) sj[k] = v;
  sj["fold_ca"] = main.fold_ca_percent;
  t.ca.push_back(main.ca_percent);
  t.ca_sd.push_back(main.ca_fold_sd);
  t.tpr.push_back(main.tpr);
  t.fpr.push_back(main.fpr);
  t.kappa.push_back(main.kappa);
  if (ev.k_folds >= 2) {
    auto krng = stream("k_fold");
    const EvaluationResult kf = evaluate_k_fold(t.plan.configured, epochs, static_cast<int>(ev.k_folds), krng);
    csv.add(subject, t.plan.key, std::to_string(ev.k_folds) + "_fold", kf);
    sj["k_fold_ca"] = kf.ca_percent;
    t.cv_ca.push_back(kf.ca_percent);
  }
  if (ev.compare_classifiers) {
    ordered_json cls;
    for (std::size_t c = 0; c < t.plan.classifiers.size(); ++c) {
      auto crng = stream("classifier/" + t.plan.classifiers[c].name);
      const EvaluationResult r = evaluate_by_instances(t.plan.classifiers[c].make, epochs, instances, repetitions, crng);
      csv.add(subject, t.plan.key, "classifier:" + t.plan.classifiers[c].name, r);
      t.classifier_ca(0, static_cast<Eigen::Index>(c)) = r.ca_percent;
      cls[t.plan.classifiers[c].name] = r.ca_percent;
    }
    sj["classifier_ca"] = cls;
  }
  if (ev.compare_csp) {
    for (std::size_t v = 0; v < t.plan.csp_variants.size(); ++v) {
      auto vrng = stream("variant/" + t.plan.csp_variants[v].name);
      const EvaluationResult r = evaluate_by_instances(t.plan.csp_variants[v].make, epochs, instances, repetitions, vrng);
      csv.add(subject, t.plan.key, "variant:" + t.plan.csp_variants[v].name, r);
      t.variant_ca[v].push_back(r.ca_percent);
      t.variant_kappa[v].push_back(r.kappa);
    }
  }
  if (ev.compare_reference && !t.plan.references.empty()) {
    ordered_json refs;
    for (std::size_t r = 0; r < t.plan.references.size(); ++r) {
      auto rrng = stream("reference/" + t.plan.references[r].name);
      // A reference with its own preprocessing (FBCCA's 3-90 Hz band, xDAWN's nine electrodes)
      // gets the session preprocessed and cut for it, as it would be online.
      const decoders::PreprocessSpec spec = t.plan.references[r].make()->preprocess();
      std::vector<decoders::Epoch> own;
      if (!same_preprocessing(spec, decoder->preprocess())) {
        own = calibration_epochs(rec.session, decoders::preprocess_offline(spec, rec.data, rec.channels, rec.fs_hz), rec.fs_hz,
                                 sc.rakshit2020.calibration.ssvep_frequencies, t.plan.epochs);
      }
      const EvaluationResult res = evaluate_by_instances(t.plan.references[r].make, own.empty() ? epochs : own, instances, repetitions, rrng);
      csv.add(subject, t.plan.key, "reference:" + t.plan.references[r].name, res);
      t.reference_ca[r].push_back(res.ca_percent);
      t.reference_kappa[r].push_back(res.kappa);
      t.reference_tpr[r].push_back(res.tpr);
      t.reference_fpr[r].push_back(res.fpr);
      refs[t.plan.references[r].name] = result_json(res);
    }
    sj["reference"] = refs;
  }
  t.per_subject.push_back(std::move(sj));
}

// metrics.json's object of one family: Table V's means, the classifier comparison with its
// Friedman test (Tables XIV-XVI, VIII), the CSP variants (Table IV), the reference methods.
// Every mean is over the subjects the family was evaluated on; null when every subject failed.
ordered_json family_json(const scenario::rakshit2020::EvaluationConfig& ev, const FamilyTotals& t) {
  const auto sd_or_null = [](const std::vector<double>& v) { return v.empty() ? ordered_json(nullptr) : ordered_json(sd_of(v)); };
  ordered_json f;
  f["ca"] = mean_or_null(t.ca);
  f["ca_sd_over_subjects"] = sd_or_null(t.ca);
  f["ca_fold_sd"] = mean_or_null(t.ca_sd);
  f["tpr"] = mean_or_null(t.tpr);
  f["fpr"] = mean_or_null(t.fpr);
  f["kappa"] = mean_or_null(t.kappa);
  f["time_s"] = t.time_s;
  if (!t.cv_ca.empty()) f["k_fold_ca"] = mean_of(t.cv_ca);
  // No figure of the paper for the ErrP decoder: null, not 0.
  f["paper_ca"] = t.plan.paper_ca_percent > 0.0 ? ordered_json(t.plan.paper_ca_percent) : ordered_json(nullptr);
  f["per_subject"] = t.per_subject;
  // Only when a subject failed: a sound run's keys are as before (the baselines compare each leaf).
  if (!t.failed.empty()) f["subjects_failed"] = failures_json(t.failed);
  // Friedman's test needs two subjects ranked on every classifier: those evaluated.
  if (ev.compare_classifiers && !t.plan.classifiers.empty() && t.classifier_ca.rows() >= 2) {
    const ml::FriedmanResult fr = ml::friedman_test(t.classifier_ca);
    ordered_json table;
    std::vector<std::string> names;
    for (const auto& c : t.plan.classifiers) names.push_back(c.name);
    table["classifiers"] = names;
    std::vector<double> mean_ca, rank_sums;
    for (Eigen::Index c = 0; c < t.classifier_ca.cols(); ++c) {
      mean_ca.push_back(t.classifier_ca.col(c).mean());
      rank_sums.push_back(fr.rank_sums[c]);
    }
    table["mean_ca"] = mean_ca;
    table["rank_sums"] = rank_sums;
    table["friedman_chi2"] = fr.statistic;
    table["critical_value"] = fr.critical_value;
    table["reject_null"] = fr.reject_null;
    f["classifier_comparison"] = table;
  }
  if (!t.plan.csp_variants.empty() && ev.compare_csp) {
    ordered_json variants = ordered_json::array();
    for (std::size_t v = 0; v < t.plan.csp_variants.size(); ++v) {
      variants.push_back({{"variant", t.plan.csp_variants[v].name}, {"ca", mean_or_null(t.variant_ca[v])}, {"kappa", mean_or_null(t.variant_kappa[v])}});
    }
    f["csp_variants"] = variants;
  }
  if (ev.compare_reference && !t.plan.references.empty()) {
    ordered_json refs = ordered_json::array();
    for (std::size_t r = 0; r < t.plan.references.size(); ++r) {
      refs.push_back({{"method", t.plan.references[r].name},
                      {"ca", mean_or_null(t.reference_ca[r])},
                      {"ca_sd_over_subjects", sd_or_null(t.reference_ca[r])},
                      {"tpr", mean_or_null(t.reference_tpr[r])},
                      {"fpr", mean_or_null(t.reference_fpr[r])},
                      {"kappa", mean_or_null(t.reference_kappa[r])}});
    }
    f["reference"] = refs;
  }
  return f;
}

// Table V, the means and then per subject.
std::string table_v_text(const scenario::Scenario& sc, const std::vector<FamilyTotals>& families) {
  const auto& ev = sc.rakshit2020.evaluation;
  std::string s = "\nTable V: per decoder, mean over subjects (pooled test folds); time = modelled processing time\n";
  s += "  decoder   CA %   (paper)  SD over folds  TPR    FPR    kappa  time s";
  if (ev.k_folds >= 2) s += "   " + std::to_string(ev.k_folds) + "-fold CA %";
  s += "\n";
  for (const FamilyTotals& t : families) {
    if (t.subjects.empty()) {
      s += "  " + t.plan.key + ": no figure, every subject failed (below)\n";
      continue;
    }
    char line[256];
    const std::string paper = t.plan.paper_ca_percent > 0.0 ? format_double("%4.1f", t.plan.paper_ca_percent) : " n/a";
    std::snprintf(line, sizeof line, "  %-7s %6.1f  (%s)   %6.2f        %5.2f  %5.2f  %5.2f  %5.3f", t.plan.key.c_str(), mean_of(t.ca),
                  paper.c_str(), mean_of(t.ca_sd), mean_of(t.tpr), mean_of(t.fpr), mean_of(t.kappa), t.time_s);
    s += line;
    if (!t.cv_ca.empty()) s += "   " + format_double("%6.1f", mean_of(t.cv_ca));
    s += "\n";
  }
  for (const FamilyTotals& t : families) {
    s += "\nTable V, " + t.plan.key + ", per subject: CA % (+- SD over the " + std::to_string(ev.instances) + " folds), TPR, FPR, kappa\n";
    for (std::size_t i = 0; i < t.ca.size(); ++i) {
      char line[160];
      std::snprintf(line, sizeof line, "  s%-3llu %6.1f (+- %5.2f)  %5.2f  %5.2f  %5.2f\n", static_cast<unsigned long long>(t.subjects[i]), t.ca[i],
                    t.ca_sd[i], t.tpr[i], t.fpr[i], t.kappa[i]);
      s += line;
    }
    s += failures_text(t.failed);
  }
  return s;
}

// The reference methods (not the paper's) beside the paper pipeline.
std::string reference_text(const std::vector<FamilyTotals>& families) {
  std::string s;
  bool header = false;
  for (const FamilyTotals& t : families) {
    if (t.subjects.empty()) continue;  // every subject failed: nothing to compare
    for (std::size_t r = 0; r < t.plan.references.size(); ++r) {
      if (!header) {
        s += "\nReference methods on the same epochs and split (field-standard, NOT the paper's; they gauge the signal)\n";
        s += "  decoder  method                          CA %   (min-max over subjects)  TPR    FPR    kappa   paper pipeline CA %\n";
        header = true;
      }
      const auto& ca = t.reference_ca[r];
      const double lo = ca.empty() ? 0.0 : *std::min_element(ca.begin(), ca.end());
      const double hi = ca.empty() ? 0.0 : *std::max_element(ca.begin(), ca.end());
      char line[256];
      std::snprintf(line, sizeof line, "  %-7s  %-30s %6.1f   (%5.1f-%5.1f)            %5.2f  %5.2f  %5.2f   %6.1f\n", t.plan.key.c_str(),
                    t.plan.references[r].name.c_str(), mean_of(ca), lo, hi, mean_of(t.reference_tpr[r]), mean_of(t.reference_fpr[r]),
                    mean_of(t.reference_kappa[r]), mean_of(t.ca));
      s += line;
    }
  }
  return s;
}

// Table IV: the CSP variants of the MI decoder.
std::string table_iv_text(const FamilyTotals& t) {
  std::string s = "\nTable IV: CSP variants (mean over subjects)     CA %   kappa   (paper: 94.1/0.89, 97.3/0.86, 98.6/0.92)\n";
  for (std::size_t v = 0; v < t.plan.csp_variants.size(); ++v) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-40s %6.1f  %5.2f\n", t.plan.csp_variants[v].name.c_str(), mean_of(t.variant_ca[v]),
                  mean_of(t.variant_kappa[v]));
    s += line;
  }
  s += "  (training time: see the decoder benchmarks in tests/bench; a run reads no clock)\n";
  return s;
}

// Tables XIV-XVI (the classifiers' CA and Friedman ranks per subject) and VIII (the test).
std::string classifier_tables_text(const FamilyTotals& t) {
  const char* table_names[] = {"XIV", "XV", "XVI"};
  const std::size_t idx = t.plan.family == scenario::rakshit2020::DecoderFamily::kSsvep ? 0 : (t.plan.family == scenario::rakshit2020::DecoderFamily::kMi ? 1 : 2);
  const ml::FriedmanResult fr = ml::friedman_test(t.classifier_ca);
  std::string s = "\nTable " + std::string(table_names[idx]) + ": " + t.plan.key + " classifiers, CA % (rank) per subject\n  sub ";
  for (const auto& c : t.plan.classifiers) {
    char cell[32];
    std::snprintf(cell, sizeof cell, "%-14s", c.name.c_str());
    s += cell;
  }
  s += "\n";
  for (Eigen::Index i = 0; i < t.classifier_ca.rows(); ++i) {
    const std::uint64_t subject = t.subjects[static_cast<std::size_t>(i)];
    s += "  s" + std::to_string(subject) + (subject < 10 ? "  " : " ");
    for (Eigen::Index c = 0; c < t.classifier_ca.cols(); ++c) {
      s += format_double("%5.1f", t.classifier_ca(i, c)) + " (" + format_double("%3.1f", fr.ranks(i, c)) + ")   ";
    }
    s += "\n";
  }
  s += "  rank sums ";
  for (Eigen::Index c = 0; c < fr.rank_sums.size(); ++c) s += format_double("%-14.1f", fr.rank_sums[c]);
  s += "\n  Table VIII: chi2_F = " + format_double("%.2f", fr.statistic) + " vs chi2(" + std::to_string(t.classifier_ca.cols() - 1) +
       ", 0.95) = " + format_double("%.2f", fr.critical_value) + ": null hypothesis " + (fr.reject_null ? "rejected" : "not rejected") + "\n";
  return s;
}

}  // namespace

ExperimentOutput run_decoders_evaluation(const scenario::Scenario& sc, const Progress& progress) { return run_decoders_evaluation(sc, progress, {}); }

ExperimentOutput run_decoders_evaluation(const scenario::Scenario& sc, const Progress& progress, const CalibrationRecordingFault& fault) {
  ExperimentOutput out;
  const auto& ev = sc.rakshit2020.evaluation;
  const int repetitions = static_cast<int>(sc.rakshit2020.calibration.repetitions);
  const int instances = static_cast<int>(ev.instances);
  if (repetitions < instances) throw std::invalid_argument("evaluation.instances exceeds calibration.repetitions");
  const auto n_subjects = static_cast<Eigen::Index>(sc.subjects.count);

  // Each subject is evaluated on its own (its recording and random streams are keyed by the
  // subject) into its own slot, on worker_threads() threads; the slots are merged in subject
  // order, so the output is the same for any thread count. A family whose evaluation throws on
  // a subject (a singular covariance, too few epochs) fails that subject for that family only;
  // a session that cannot be recorded fails it for every family (issue 17).
  struct SubjectSlot {
    std::vector<FamilyTotals> families;
    std::vector<std::string> csv_rows;                  // per family
    std::vector<std::optional<std::string>> failure;    // per family: why it failed
    std::optional<kernel::Time> recorded_at;            // unset: the session could not be recorded
    std::int64_t samples = 0;
  };
  std::vector<SubjectSlot> slots(static_cast<std::size_t>(n_subjects));
  parallel_for(
      slots.size(),
      [&](std::size_t i) {
        const auto subject = static_cast<std::uint64_t>(sc.subjects.first + static_cast<Eigen::Index>(i));
        SubjectSlot& slot = slots[i];
        slot.families = plan_families(sc, 1);
        slot.csv_rows.resize(slot.families.size());
        slot.failure.resize(slot.families.size());
        std::optional<CalibrationRecording> rec;
        try {
          rec = record_calibration_session(sc, subject);
          if (fault) fault(subject, *rec);
        } catch (...) {
          const std::string reason = "calibration session: " + current_failure_reason();
          for (auto& f : slot.failure) f = reason;
          return;
        }
        slot.recorded_at = rec->session.end;
        slot.samples = static_cast<std::int64_t>(rec->data.cols());
        for (std::size_t f = 0; f < slot.families.size(); ++f) {
          TrialsCsv rows(false);
          try {
            evaluate_subject(sc, *rec, subject, slot.families[f], rows);
            slot.csv_rows[f] = rows.take();
          } catch (...) {
            // Named as the closed loop names a failed calibration ("mi decoder: ...").
            slot.failure[f] = slot.families[f].plan.key + " decoder: " + current_failure_reason();
          }
        }
      },
      progress, "subjects evaluated");
  std::vector<FamilyTotals> families = plan_families(sc, n_subjects);
  std::vector<SubjectFailure> failures;  // every family's, by subject then family
  TrialsCsv csv;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const auto subject = static_cast<std::uint64_t>(sc.subjects.first + static_cast<std::int64_t>(i));
    SubjectSlot& slot = slots[i];
    const kernel::Time at = slot.recorded_at.value_or(kernel::Time{});
    if (slot.recorded_at) {
      out.events.record(at, "evaluation", "subject_recorded", {{"subject", static_cast<std::int64_t>(subject)}, {"samples", slot.samples}});
    }
    for (std::size_t f = 0; f < families.size(); ++f) {
      if (slot.failure[f]) {
        const SubjectFailure failure{subject, *slot.failure[f]};
        families[f].failed.push_back(failure);
        families[f].per_subject.push_back({{"subject", subject}, {"failed", failure.reason}});
        failures.push_back(failure);
        record_failures(out.events, at, {failure}, families[f].plan.key);
        continue;
      }
      append_subject(families[f], std::move(slot.families[f]), subject);
      csv.append(slot.csv_rows[f]);
    }
    slot = SubjectSlot{};  // free the subject's totals as soon as they are merged
  }
  for (FamilyTotals& t : families) t.classifier_ca.conservativeResize(static_cast<Eigen::Index>(t.subjects.size()), Eigen::NoChange);
  out.trials_csv = csv.take();

  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "decoders";
  out.metrics["seed"] = sc.seed;
  out.metrics["subjects"] = sc.subjects.count;
  out.metrics["instances"] = instances;
  out.metrics["repetitions"] = repetitions;
  // Only when a subject failed (a sound run's keys are as before): every failure, its reason
  // naming the family; each family's own are in its object.
  if (!failures.empty()) out.metrics["subjects_failed"] = failures_json(failures);
  for (const FamilyTotals& t : families) out.metrics[t.plan.key] = family_json(ev, t);

  std::string& s = out.summary;
  s += sc.name + " (decoders), seed " + std::to_string(sc.seed) + ": " + count_of(static_cast<std::size_t>(sc.subjects.count), "subject", "subjects") + ", " +
       std::to_string(repetitions) + " calibration repetitions, " + std::to_string(instances) + " instances (train 6, test 1, rotated)\n";
  s += table_v_text(sc, families);
  if (ev.compare_reference) s += reference_text(families);
  for (const FamilyTotals& t : families)
    if (!t.plan.csp_variants.empty() && ev.compare_csp && !t.subjects.empty()) s += table_iv_text(t);
  if (ev.compare_classifiers)
    for (const FamilyTotals& t : families)  // the ErrP has no classifier table; Friedman's test needs two subjects
      if (!t.plan.classifiers.empty() && t.classifier_ca.rows() >= 2) s += classifier_tables_text(t);
  return out;
}

}  // namespace bcisim::run
