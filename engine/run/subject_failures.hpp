#pragma once
// Subjects whose offline evaluation could not be completed (issue 17, numerical faults): a
// singular covariance in CSP or LDA, too few usable epochs, a detector that refuses a NaN in
// the recording. `bcisim evaluate` fails that subject (or that subject's decoder family) with
// its reason and goes on with the next one, as the closed loop does with a failed calibration.
//
// The convention every evaluate experiment follows (rakshit2020/decoders, ha2021/offline,
// bhattacharyya/offline, realism):
//   - a failed subject is left out of every mean, SD and test (Friedman) of what it failed;
//   - a mean over no subject is null, never 0 and never NaN;
//   - per-subject arrays keep one entry per subject, null where the subject failed;
//   - only when something failed: metrics.json has "subjects_failed" (a list of {subject,
//     reason}), the event log an ("evaluation", "failure") event per failure, and the summary
//     one "failed: subject k: reason" line each. The metrics of a sound run keep their keys, so
//     the regression baselines (which compare every leaf) are unchanged by this.
//   - the run itself completes (exit 0): the failures are results, not errors of the run.
#include <cstdint>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/kernel/event_log.hpp"

namespace bcisim::run {

struct SubjectFailure {
  std::uint64_t subject = 0;
  std::string reason;  // what() of what stopped it, one line
};

// The reason of the exception being handled (call inside a catch block): what() of a
// std::exception, "unknown error" otherwise, on one line.
std::string current_failure_reason();

// [{subject, reason}, ...] in the given order.
nlohmann::ordered_json failures_json(const std::vector<SubjectFailure>& failures);

// One ("evaluation", "failure") event per failure, at time t, with the subject, the reason and,
// when not empty, what failed (a decoder family, a benchmark).
void record_failures(kernel::EventLog& log, kernel::Time t, const std::vector<SubjectFailure>& failures, const std::string& what = {});

// "  failed: subject k: reason\n" per failure (prefix before "subject", e.g. "mi decoder, ").
std::string failures_text(const std::vector<SubjectFailure>& failures, const std::string& prefix = {});

// The mean of v, null when v is empty.
nlohmann::ordered_json mean_or_null(const std::vector<double>& v);

// An array with one entry per subject: the value, or null where the subject failed.
nlohmann::ordered_json per_subject_or_null(const std::vector<std::optional<double>>& v);

}  // namespace bcisim::run
