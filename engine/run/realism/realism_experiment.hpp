#pragma once
// The `realism/benchmarks` experiment (`bcisim evaluate scenarios/realism.yaml`): every simulated
// subject records the sessions of benchmark_sessions.hpp, the field's standard decoders are
// evaluated on them the way the published studies evaluated theirs, and the result is set beside
// the published real-data figures (published_anchors()), each cited.
//
// Evaluations (all offline, zero-phase band-pass of the continuous recording, no re-referencing
// beyond eeg_synth's reference: MOABB's paradigms do not re-reference):
//  * SSVEP: per window length, the training-free argmax of standard CCA (Lin et al. 2006, Nh = 3)
//    and of FBCCA (Chen et al. 2015; sub-bands 8n Hz to 88 Hz for Kalunga's 13-21 Hz, bcisim's
//    6n Hz to 80 Hz for Ha's 7.4-13.7 Hz; Nh = 5) over every gaze trial: accuracy, %, of the
//    classes without rest (Kalunga's 3-class figure, Ha's 5-class Table 1); and ensemble TRCA
//    (Nakanishi et al. 2018, the same filter bank), trained leaving one repetition out.
//  * MI and P300: stratified k-fold over the epochs (MOABB's within-session evaluation: 5 folds,
//    shuffled), ROC-AUC of the decision value of each test fold, averaged over the folds (MOABB's
//    two-class score), and the accuracy of the pooled test decisions.
//    MI: CSP (8 filters, log-power) + LDA; Riemannian MDM; tangent space + logistic regression
//    (Ledoit-Wolf covariances; MOABB's pipelines use OAS, a shrinkage of the same family).
//    P300: xDAWN (2 filters, MOABB's XDAWN + LDA) + shrinkage LDA on the filtered waveform;
//    xDAWN covariances (Barachant and Congedo 2014) + MDM, and + tangent space + LR (MOABB's
//    XDAWNCov + TS uses a linear SVM: the same linear model family on the same features).
// Every subject's figures go to trials.csv; metrics.json has per benchmark, method and condition
// the mean, SD, minimum and maximum over subjects, the published figure and the difference.
//
// A (benchmark, subject) session whose evaluation throws (issue 17, numerical faults: a recording
// that is not finite, a singular covariance in CSP or xDAWN) fails alone, with its reason, and
// the other sessions are evaluated (engine/run/subject_failures.hpp): that subject is left out of
// the benchmark's mean, SD, minimum and maximum (null over no subject, as are the difference and
// the verdict then), its per_subject entries of the benchmark are null, it has none of the
// benchmark's rows in trials.csv; its P300 draws are not counted. A benchmark whose every session
// failed still lists its figures, all null. Only then metrics.json has "subjects_failed" (each
// {subject, reason, benchmark}), the event log an ("evaluation", "failure") event per failed
// session (its "of" the benchmark) and the summary a "failed: <benchmark>, subject k: reason"
// line each, under the benchmark.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/run/experiment_output.hpp"
#include "engine/run/progress.hpp"
#include "engine/run/realism/benchmark_sessions.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run::realism {

// A published real-data figure a benchmark is judged by.
struct PublishedAnchor {
  std::string benchmark;  // scenario key of the benchmark, "kalunga2016_ssvep", ...
  std::string method;     // the method as the source names it
  std::string ours;       // the bcisim method it is compared with ("" = context only)
  double condition = 0;   // window length (SSVEP), s; 0 otherwise
  std::string metric;     // "accuracy_pct" or "auc_pct"
  double mean = 0;
  double sd = 0;          // over subjects (0 = not given)
  double low = 0, high = 0;  // range over subjects (low == high == 0: not given)
  std::string source;     // citation
};
const std::vector<PublishedAnchor>& published_anchors();

ExperimentOutput run_realism_benchmarks(const scenario::Scenario& scenario, const Progress& progress);

// The test hook of issue 17: `fault` (when set) changes subject `subject`'s session (of the
// benchmark session.protocol.benchmark) before any decoder sees it, for faults no scenario can
// reach (a NaN, a duplicated channel).
using BenchmarkSessionFault = std::function<void(std::uint64_t subject, BenchmarkSession& session)>;
ExperimentOutput run_realism_benchmarks(const scenario::Scenario& scenario, const Progress& progress, const BenchmarkSessionFault& fault);

}  // namespace bcisim::run::realism
