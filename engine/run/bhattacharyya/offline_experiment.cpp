#include "engine/run/bhattacharyya/offline_experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/run/bhattacharyya/decoder_options.hpp"
#include "engine/run/bhattacharyya/training_features.hpp"
#include "engine/run/subject_failures.hpp"
#include "engine/run/text_format.hpp"
#include "models/decoders/preprocessor.hpp"
#include "models/ml/classification_metrics.hpp"
#include "models/ml/data_split.hpp"
#include "models/ml/friedman_test.hpp"

namespace bcisim::run::bhattacharyya {
namespace {

using nlohmann::ordered_json;
namespace dec = decoders::bhattacharyya;

// Table 2 of the paper: the mean accuracy and average rank of each classifier over its 13 subjects.
struct PaperColumn {
  const char* classifier;
  double accuracy_pct;
  double mean_rank;
};
constexpr std::array<PaperColumn, 6> kPaperTable2{{{"gaussian_nb", 76.88, 1.38},
                                                   {"svc_linear", 74.08, 2.35},
                                                   {"svc", 72.48, 2.69},
                                                   {"svc_sigmoid", 62.72, 4.92},
                                                   {"knn", 61.92, 5.38},
                                                   {"lda", 65.41, 4.27}}};
constexpr double kPaperFriedmanChi2 = 46.598;  // Section 4.1, eq. (14) with k = 6, N = 13

const PaperColumn* paper_column(const std::string& classifier) {
  for (const PaperColumn& c : kPaperTable2) {
    if (classifier == c.classifier) return &c;
  }
  return nullptr;
}

struct Scores {
  double accuracy_pct = 0;          // Table 2: final output on imagery windows
  double with_rest_accuracy_pct = 0;
  double level1_accuracy_pct = 0;   // left / right / none, every window
  double trial_vote_accuracy_pct = 0;
  double kappa = 0;                 // imagery windows, labels 0..6
};

Scores cross_validate(const scenario::Scenario& sc, const TrainingFeatures& f, const std::vector<ml::Split>& folds, const std::string& classifier) {
  const dec::MiTreeDecoderOptions options = to_tree_options(sc.bhattacharyya.decoder, classifier);
  std::vector<int> predicted(f.label.size(), -1);
  for (const ml::Split& fold : folds) {
    std::vector<bool> in_test(f.trial_movement.size(), false);
    for (int t : fold.test) in_test[static_cast<std::size_t>(t)] = true;
    std::vector<int> train_rows, test_rows;
    for (std::size_t i = 0; i < f.label.size(); ++i) (in_test[static_cast<std::size_t>(f.trial[i])] ? test_rows : train_rows).push_back(static_cast<int>(i));
    dec::MiTreeDecoder decoder(options, node_factory(sc.bhattacharyya.decoder, classifier));
    decoder.fit_features(ml::take_rows(f.x, train_rows), ml::take(f.label, train_rows));
    for (int r : test_rows) predicted[static_cast<std::size_t>(r)] = decoder.decide(f.x.row(r).transpose()).label;
  }
  Scores s;
  ml::Labels truth_mi, pred_mi;
  int all_correct = 0, level1_correct = 0;
  std::vector<std::array<int, 7>> votes(f.trial_movement.size(), std::array<int, 7>{});
  for (std::size_t i = 0; i < f.label.size(); ++i) {
    all_correct += predicted[i] == f.label[i];
    level1_correct += dec::side_of(predicted[i]) == dec::side_of(f.label[i]);
    if (f.label[i] == dec::kNoMovement) continue;
    truth_mi.push_back(f.label[i]);
    pred_mi.push_back(predicted[i]);
    ++votes[static_cast<std::size_t>(f.trial[i])][static_cast<std::size_t>(predicted[i])];
  }
  const ml::ConfusionMatrix cm(truth_mi, pred_mi, {0, 1, 2, 3, 4, 5, 6});
  s.accuracy_pct = cm.accuracy_percent();
  s.kappa = cm.cohen_kappa();
  s.with_rest_accuracy_pct = 100.0 * all_correct / static_cast<double>(f.label.size());
  s.level1_accuracy_pct = 100.0 * level1_correct / static_cast<double>(f.label.size());
  int trial_correct = 0;
  for (std::size_t t = 0; t < votes.size(); ++t) {
    // The most frequent label of the trial's windows; a tie goes to the lowest label.
    const auto winner = static_cast<int>(std::max_element(votes[t].begin(), votes[t].end()) - votes[t].begin());
    trial_correct += winner == f.trial_movement[t];
  }
  s.trial_vote_accuracy_pct = 100.0 * trial_correct / static_cast<double>(votes.size());
  return s;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}
// The SD over the subjects evaluated: null over none (issue 17), 0 over one (as before).
ordered_json sd_or_null(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}
// A figure of the Friedman test, null when it is not finite (the tie-corrected statistic of rows
// that tie throughout divides 0 by 0): metrics.json never holds a NaN (issue 17). nlohmann::json
// writes a NaN as null, so the bytes of metrics.json are the same as before.
ordered_json finite_or_null(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

// A figure of the summary: the number as `format`, or "none" when no subject was evaluated.
std::string text_of(const ordered_json& v, const char* format) { return v.is_number() ? format_double(format, v.get<double>()) : "none"; }

// One subject's evaluation, kept only when it completed.
struct SubjectScores {
  std::vector<Scores> per_classifier;  // in offline.classifiers' order
  int windows = 0, imagery_windows = 0;
};

}  // namespace

ExperimentOutput run_offline_evaluation(const scenario::Scenario& sc, const Progress& progress) { return run_offline_evaluation(sc, progress, {}); }

ExperimentOutput run_offline_evaluation(const scenario::Scenario& sc, const Progress& progress, const TrainingFeaturesFault& fault) {
  const auto& b = sc.bhattacharyya;
  const std::vector<std::string>& classifiers = b.offline.classifiers;
  const auto n_subjects = static_cast<Eigen::Index>(sc.subjects.count);
  const auto k = static_cast<Eigen::Index>(classifiers.size());
  // Per subject its scores, or its failure (issue 17): a subject that throws midway keeps none
  // of the classifiers it had already cross-validated.
  std::vector<std::optional<SubjectScores>> scores(static_cast<std::size_t>(n_subjects));
  std::vector<SubjectFailure> failures;
  ExperimentOutput out;
  out.trials_csv = "subject,classifier,accuracy_pct,with_rest_accuracy_pct,level1_accuracy_pct,trial_vote_accuracy_pct,kappa,rank\n";
  std::vector<std::uint64_t> indices;
  for (Eigen::Index i = 0; i < n_subjects; ++i) {
    report(progress, "subjects evaluated", i, n_subjects);
    const auto index = static_cast<std::uint64_t>(sc.subjects.first + i);
    indices.push_back(index);
    try {
      TrainingFeatures f = training_features(sc, index, Filtering::kZeroPhase);
      if (fault) fault(index, f);
      refuse_non_finite(f);
      SubjectScores s;
      s.windows = static_cast<int>(f.label.size());
      s.imagery_windows = static_cast<int>(std::count_if(f.label.begin(), f.label.end(), [](int l) { return l != 0; }));
      kernel::RandomStream fold_rng(kernel::StreamKey{.seed = sc.seed, .subject = index, .path = "offline/folds"});
      const std::vector<ml::Split> folds = ml::stratified_k_fold(f.trial_movement, static_cast<int>(b.offline.folds), fold_rng);
      for (Eigen::Index j = 0; j < k; ++j) s.per_classifier.push_back(cross_validate(sc, f, folds, classifiers[static_cast<std::size_t>(j)]));
      scores[static_cast<std::size_t>(i)] = std::move(s);
    } catch (...) {
      failures.push_back({index, current_failure_reason()});
    }
  }
  report(progress, "subjects evaluated", n_subjects, n_subjects);
  // The accuracy matrix of the subjects evaluated, one row each (rows[r] is its subject's slot);
  // the windows of the last of them, as before (every subject has the protocol's windows).
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (scores[i]) rows.push_back(i);
  const auto n_ok = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd accuracy(n_ok, k);
  for (Eigen::Index r = 0; r < n_ok; ++r)
    for (Eigen::Index j = 0; j < k; ++j) accuracy(r, j) = scores[rows[static_cast<std::size_t>(r)]]->per_classifier[static_cast<std::size_t>(j)].accuracy_pct;
  // ml::friedman_test needs a row: with no subject evaluated there is no test (its fields null).
  const std::optional<ml::FriedmanResult> friedman = n_ok >= 1 ? std::optional<ml::FriedmanResult>(ml::friedman_test(accuracy)) : std::nullopt;
  ordered_json windows_per_subject = 0, imagery_windows = 0;
  if (!rows.empty()) {
    windows_per_subject = scores[rows.back()]->windows;
    imagery_windows = scores[rows.back()]->imagery_windows;
  } else if (n_subjects > 0) {
    windows_per_subject = nullptr;
    imagery_windows = nullptr;
  }

  out.metrics["scenario"] = sc.name;
  out.metrics["experiment"] = "bhattacharyya/offline";
  out.metrics["seed"] = sc.seed;
  out.metrics["subjects"] = sc.subjects.count;
  if (!failures.empty()) out.metrics["subjects_failed"] = failures_json(failures);
  out.metrics["sampling_rate_hz"] = sc.eeg.sampling_rate;
  out.metrics["trials_per_subject"] = b.protocol.sessions * b.protocol.trials_per_session;
  out.metrics["windows_per_subject"] = windows_per_subject;
  out.metrics["imagery_windows_per_subject"] = imagery_windows;
  out.metrics["folds"] = b.offline.folds;
  ordered_json table = ordered_json::object();
  std::string best;
  double best_rank = 1e300;
  for (Eigen::Index j = 0; j < k; ++j) {
    const std::string& name = classifiers[static_cast<std::size_t>(j)];
    std::vector<double> acc, rest, level1, vote, kappa;
    std::vector<std::optional<double>> per_subject_acc;
    for (const std::optional<SubjectScores>& subject : scores) {
      if (!subject) {
        per_subject_acc.emplace_back();
        continue;
      }
      const Scores& s = subject->per_classifier[static_cast<std::size_t>(j)];
      acc.push_back(s.accuracy_pct);
      per_subject_acc.emplace_back(s.accuracy_pct);
      rest.push_back(s.with_rest_accuracy_pct);
      level1.push_back(s.level1_accuracy_pct);
      vote.push_back(s.trial_vote_accuracy_pct);
      kappa.push_back(s.kappa);
    }
    ordered_json mean_rank = nullptr;
    if (friedman) {
      const double r = friedman->rank_sums(j) / static_cast<double>(n_ok);
      mean_rank = r;
      if (r < best_rank) {
        best_rank = r;
        best = name;
      }
    }
    ordered_json c;
    c["heading"] = std::string(table2_heading(name));
    c["accuracy_pct"] = mean_or_null(acc);
    c["accuracy_sd_over_subjects"] = sd_or_null(acc);
    c["mean_rank"] = mean_rank;
    c["kappa"] = mean_or_null(kappa);
    c["with_rest_accuracy_pct"] = mean_or_null(rest);
    c["level1_accuracy_pct"] = mean_or_null(level1);
    c["trial_vote_accuracy_pct"] = mean_or_null(vote);
    c["per_subject_accuracy_pct"] = per_subject_or_null(per_subject_acc);
    if (const PaperColumn* p = paper_column(name)) c["paper"] = ordered_json{{"accuracy_pct", p->accuracy_pct}, {"mean_rank", p->mean_rank}};
    table[name] = std::move(c);
  }
  out.metrics["classifiers"] = std::move(table);
  out.metrics["best_classifier"] = friedman ? ordered_json(best) : ordered_json(nullptr);
  // n: the subjects ranked, those evaluated.
  out.metrics["friedman"] = ordered_json{{"k", k},
                                         {"n", n_ok},
                                         {"statistic", friedman ? finite_or_null(friedman->statistic) : nullptr},
                                         {"tie_corrected_statistic", friedman ? finite_or_null(friedman->tie_corrected_statistic) : nullptr},
                                         {"critical_value", friedman ? finite_or_null(friedman->critical_value) : nullptr},
                                         {"p_value", friedman ? finite_or_null(friedman->p_value) : nullptr},
                                         {"reject_null", friedman ? ordered_json(friedman->reject_null) : nullptr},
                                         {"paper_statistic", kPaperFriedmanChi2}};
  out.metrics["chance_pct"] = 100.0 / 6.0;
  out.metrics["paper"] = ordered_json{{"best_classifier", "gaussian_nb"}, {"subjects", 13}};

  // The subjects evaluated, each with its rank row of the Friedman matrix; a failed subject has no rows.
  for (Eigen::Index r = 0; r < n_ok; ++r) {
    const std::size_t i = rows[static_cast<std::size_t>(r)];
    for (Eigen::Index j = 0; j < k; ++j) {
      const Scores& s = scores[i]->per_classifier[static_cast<std::size_t>(j)];
      out.trials_csv += std::to_string(indices[i]) + "," + classifiers[static_cast<std::size_t>(j)] + "," +
                        format_double("%.4f", s.accuracy_pct) + "," + format_double("%.4f", s.with_rest_accuracy_pct) + "," +
                        format_double("%.4f", s.level1_accuracy_pct) + "," + format_double("%.4f", s.trial_vote_accuracy_pct) + "," +
                        format_double("%.4f", s.kappa) + "," + format_double("%g", friedman->ranks(r, j)) + "\n";
    }
  }
  record_failures(out.events, kernel::Time{}, failures);

  std::string& t = out.summary;
  t = sc.name + " (bhattacharyya/offline), seed " + std::to_string(sc.seed) + ": " +
      count_of(static_cast<std::size_t>(n_subjects), "subject", "subjects") + ", " + std::to_string(b.protocol.sessions) + " x " +
      std::to_string(b.protocol.trials_per_session) + " trials, " +
      (windows_per_subject.is_number() ? std::to_string(imagery_windows.get<int>()) + " imagery + " +
                                             std::to_string(windows_per_subject.get<int>() - imagery_windows.get<int>()) + " rest windows"
                                       : std::string("no subject's windows")) +
      " of " + format_double("%g", b.decoder.window) + " s each, " + std::to_string(b.offline.folds) + "-fold CV over trials\n";
  t += "Table 2: six-class accuracy of the final output (%), our mean over subjects (rank) | paper (rank); chance 16.7 %\n";
  for (Eigen::Index j = 0; j < k; ++j) {
    const std::string& name = classifiers[static_cast<std::size_t>(j)];
    const auto& c = out.metrics["classifiers"][name];
    std::string line = "  " + std::string(table2_heading(name)) + std::string(6 - std::min<std::size_t>(5, table2_heading(name).size()), ' ') +
                       text_of(c["accuracy_pct"], "%6.2f") + " +- " + text_of(c["accuracy_sd_over_subjects"], "%5.2f") + " (" +
                       text_of(c["mean_rank"], "%.2f") + ")";
    if (const PaperColumn* p = paper_column(name)) line += "  |  " + format_double("%6.2f", p->accuracy_pct) + " (" + format_double("%.2f", p->mean_rank) + ")";
    line += "   kappa " + text_of(c["kappa"], "%.3f") + ", with rest " + text_of(c["with_rest_accuracy_pct"], "%.1f") + " %, level 1 " +
            text_of(c["level1_accuracy_pct"], "%.1f") + " %, trial vote " + text_of(c["trial_vote_accuracy_pct"], "%.1f") + " %\n";
    t += line;
  }
  if (friedman) {
    t += "Friedman (eq. 14): chi2_F = " + format_double("%.3f", friedman->statistic) + " (paper 46.598), critical chi2(" + std::to_string(k - 1) +
         ", 0.05) = " + format_double("%.2f", friedman->critical_value) + ", p = " + format_double("%.3g", friedman->p_value) + ": " +
         (friedman->reject_null ? "classifiers differ" : "no significant difference") + "; best by mean rank: " + std::string(table2_heading(best)) +
         " (paper: NB)\n";
  } else {
    t += "Friedman (eq. 14): no subject evaluated, no test\n";
  }
  t += failures_text(failures);
  return out;
}

}  // namespace bcisim::run::bhattacharyya
