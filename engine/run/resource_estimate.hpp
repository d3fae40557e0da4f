#pragma once
// Resource limits (issue 17 part 6): a scenario whose size would need more disk or memory than
// the machine has (10^4 subjects x 28 channels at 512 Hz written as EDF is 0.6 TB) is refused
// before anything is written, with the estimate, the limit and the keys that drive it, instead
// of filling the disk or running out of memory halfway.
//
// The estimate is computed from the scenario alone (no simulation):
//  * disk: the EDF+ recordings of the synth experiments (exact but for the annotation slot:
//    header + one record a second of channels x rate int16 samples), plus the temporary
//    "<edf>.samples.part" of the recording being closed; events.jsonl, trials.csv, trace.csv and
//    metrics.json, from figures measured per unit of the experiment (a second of recording, a
//    movement of a link, a meal, a run: the constants in resource_estimate.cpp say where from);
//  * memory: the recordings an experiment keeps in memory to cut epochs from (decoder
//    evaluation and calibration: channels x samples doubles, the raw and one preprocessed
//    copy, one per subject in flight on the worker threads), and the outputs held until the
//    run writes them (the event log as records, then as text, trials.csv, trace.csv).
// It is an estimate to refuse what cannot fit, not an accounting: small fixed costs (the
// program, the head model, the arm) are left out, so a run refused is at least that large.
//
// The limits: disk = the space available to an unprivileged user on the file system of the
// output directory (its nearest existing ancestor); memory = MemAvailable of /proc/meminfo (the
// physical memory the kernel can give without swapping; sysconf(_SC_AVPHYS_PAGES) where there is
// none). Both can be set, in bytes, by the environment: BCISIM_DISK_LIMIT_BYTES,
// BCISIM_MEMORY_LIMIT_BYTES (to test, or to allow a run the estimate refuses).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/origin.hpp"
#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

enum class Resource { kDisk, kMemory };

// One part of the estimate, e.g. the EDF recordings.
struct ResourceTerm {
  Resource resource = Resource::kDisk;
  std::string what;               // "EDF recordings: 10000 x 28 channels x 512 Hz x 2042 s x 2 bytes"
  double bytes = 0;               // double: the product of the keys' maxima exceeds 2^64
  std::vector<std::string> keys;  // the scenario keys that drive it, the most telling first
};

struct ResourceEstimate {
  std::vector<ResourceTerm> terms;
  double total(Resource resource) const;
  // The largest term of a resource, nullptr when it has none.
  const ResourceTerm* largest(Resource resource) const;
};

// `threads`: the subjects simulated at once (run::worker_threads(), bcisim -j).
ResourceEstimate estimate_resources(const scenario::Scenario& scenario, std::size_t threads);

struct ResourceLimit {
  double bytes = 0;          // infinity when it cannot be found out (nothing is refused then)
  std::string description;   // after the figure: "free under /work/main/results", "of memory available (MemAvailable)"
  std::string basis;         // where the figure comes from, when the description does not say: "MemAvailable in /proc/meminfo"
  bool overridden = false;   // set by BCISIM_DISK_LIMIT_BYTES / BCISIM_MEMORY_LIMIT_BYTES
};
struct ResourceLimits {
  ResourceLimit disk, memory;
};
// The limits for a run writing into `out_dir` (which need not exist yet). Throws
// scenario::ScenarioError (located at "environment") for an override that is not a whole number.
ResourceLimits resource_limits(const std::filesystem::path& out_dir);

// Where a key of the scenario was set, for the error message (file:line:col).
using KeyLocator = std::function<scenario::Origin(std::string_view key_path)>;
// The locator of a scenario file and its --set options (as load_scenario reads them): a key left
// to its default is located at its nearest enclosing section the file has.
KeyLocator locate_keys_in(const std::filesystem::path& scenario_file, const std::vector<std::string>& set_overrides);

// Throws scenario::ScenarioError when the estimate of a resource exceeds its limit, located at
// the first key of its largest term (the CLI prints it and exits 2):
//   <file:line:col>: subjects.count: expected a run whose files fit in the 81.5 GB free under
//   results (BCISIM_DISK_LIMIT_BYTES sets another limit), got an estimated 590.3 GB of files
//   (EDF recordings: 10000 x 28 channels x 512 Hz x 2042 s x 2 bytes = 588.9 GB; ...; driven by
//   subjects.count, eeg.channels, eeg.sampling_rate, calibration.repetitions); nothing was written
// (both resources over: one line each). `locate` may be empty: the error is then located at
// "scenario '<name>'".
void check_resources(const scenario::Scenario& scenario, const ResourceEstimate& estimate, const ResourceLimits& limits,
                     const KeyLocator& locate = {});

// "603.2 GB", "1.5 MB", "512 bytes" (powers of 1000).
std::string format_bytes(double bytes);

}  // namespace bcisim::run
