#include "engine/run/resource_estimate.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "engine/kernel/event_log.hpp"
#include "engine/scenario/document_loader.hpp"
#include "engine/scenario/overrides.hpp"
#include "engine/scenario/scenario_error.hpp"
#include "engine/scenario/tree.hpp"

namespace bcisim::run {
namespace {

using scenario::Experiment;

// ---- Measured figures ------------------------------------------------------------------------
// Bytes of the text outputs per unit of an experiment and the copies of a recording an
// experiment holds, measured with the shipped scenarios at small counts (on the outputs of
// commit 7539d5a; tests/run/resource_estimate_test.cpp runs small scenarios and checks that
// the estimate stays within a factor of what they write, so that a change of the outputs that
// makes a figure stale shows there).
struct Figures {
  double per_recorded_second = 0;  // events.jsonl of a synth: cues, ERPs, blinks per second recorded
  double per_recording = 0;        // metrics.json and trials.csv per recording (synth) or per subject (evaluations)
  double per_unit = 0;             // everything per movement of a link / meal / run of the closed loops
  double event_line = 0;           // mean bytes of an events.jsonl line (for the records in memory)
  double copies = 0;               // memory per second of recording in flight, in recordings (raw + preprocessed + epochs)
};
// rakshit2020/synth, 2 subjects x 4 repetitions (276 s): events.jsonl 18703 bytes in 137 lines,
// metrics.json 6702; ha2021/synth, 2 x 2 trials (466 s): 32213 in 232 lines, metrics 1482;
// bhattacharyya/synth, 2 x 2 sessions of 12 trials (348 s): 32765 in 229 lines, metrics 4922.
constexpr Figures kRakshitSynth{.per_recorded_second = 68, .per_recording = 3400, .event_line = 137};
constexpr Figures kHa2021Synth{.per_recorded_second = 70, .per_recording = 800, .event_line = 139};
constexpr Figures kBhattacharyyaSynth{.per_recorded_second = 95, .per_recording = 1300, .event_line = 143};
// The evaluations: trials.csv and metrics.json per subject; the peak resident memory grows, per
// byte of one recording (-j 1, two session lengths), by 5.6 (rakshit2020/decoders: the epochs of
// the four families, the PSO's features), 4.3 (ha2021/offline: a preprocessed copy per detector),
// 3.0 (bhattacharyya/offline and online: a session and its filtered copy at a time).
constexpr Figures kRakshitDecoders{.per_recording = 3000, .copies = 6};
constexpr Figures kHa2021Offline{.per_recording = 1000, .copies = 4.5};
constexpr Figures kBhattacharyyaOffline{.per_recording = 1000, .copies = 3.2};
// rakshit2020/closed_loop per movement of a link (subjects x trials x links): 2.9 kB with the
// proposed scheme's oracle twins (events.jsonl lines of 124 bytes, a trials.csv row), 2.7 kB with
// real decoders (which take 1.6 movements a target, with fewer events); the calibration holds
// 2.5 recordings per subject in flight.
constexpr Figures kRakshitClosedLoop{.per_unit = 3000, .event_line = 124, .copies = 3};
// trace.csv of the closed loop: a row of 51 bytes every trace.every over 9.4 s a movement (oracle twins).
constexpr double kClosedLoopTraceRowBytes = 52;
constexpr double kClosedLoopTracedSeconds = 10;
// ha2021/meal: 5.5 kB a meal (events.jsonl lines of 92 bytes); the real detectors' calibration
// holds 1.5 recordings; trace.csv a row of 214 bytes every trace.every over 61 s a meal.
constexpr Figures kHa2021Meal{.per_unit = 5500, .event_line = 92, .copies = 2};
constexpr double kMealTraceRowBytes = 214;
constexpr double kMealTracedSeconds = 61;
// bhattacharyya/online per run: 42 kB with the real decoder (every decision is logged: lines of
// 177 bytes), 1.7 kB with its oracle twin.
constexpr Figures kBhattacharyyaOnline{.per_unit = 45000, .event_line = 177, .copies = 3.2};
constexpr Figures kBhattacharyyaOnlineOracle{.per_unit = 2000, .event_line = 177};

// scenario.resolved.yaml and the part of metrics.json that does not grow with the run.
constexpr double kFixedOutputBytes = 7000;

// EDF+ (eeg_synth/edf_writer.hpp): a 256-byte header per signal and the main one, then one
// record a second (EdfOptions::record_duration_s) of int16 samples per channel and an
// annotation slot as large as the fullest record needs (80 to 220 bytes in the shipped sessions).
constexpr double kEdfAnnotationSlotBytes = 160;

// An event record in memory: the record, its strings' and fields' heap blocks (about four fields
// a record), as the log keeps them until the run writes events.jsonl.
constexpr double kEventRecordBytes = sizeof(kernel::EventRecord) + 4 * sizeof(kernel::Field) + 3 * 32;

// ---- The recording of each system's session ---------------------------------------------------
struct Session {
  double seconds = 0;             // one recording
  double per_subject = 1;         // recordings per subject
  std::vector<std::string> keys;  // the keys that set its length (and count)
};

// Rakshit 2020 Section V.B (models/subject/rakshit2020/calibration_protocol.cpp): per repetition a
// fixation, a gaze per LED, two MI cues and two crossing slides, each followed by a rest.
Session rakshit_session(const scenario::Scenario& sc) {
  const auto& c = sc.rakshit2020.calibration;
  const double leds = static_cast<double>(c.ssvep_frequencies.size());
  const double repetition = c.fixation + leds * c.gaze + 2 * c.motor_imagery + 2 * c.crossing_slide + (leds + 5) * c.rest;
  return {.seconds = c.lead_in + static_cast<double>(c.repetitions) * repetition, .keys = {"calibration.repetitions"}};
}

// Ha 2021 Section 2.1.2 (models/subject/ha2021/offline_protocol.cpp): per trial a cycle per LED
// (three instructions, the blink window, the gaze, the chewing), rests between trials.
Session ha2021_session(const scenario::Scenario& sc) {
  const auto& p = sc.ha2021.protocol;
  const double cycle = 3 * p.instruction + p.blink_window + p.gaze + p.chew;
  const double trials = static_cast<double>(p.trials);
  return {.seconds = p.lead_in + trials * static_cast<double>(p.led_frequencies.size()) * cycle + (trials - 1) * p.rest_between_trials + p.tail,
          .keys = {"protocol.trials"}};
}

// Bhattacharyya Section 3.2 (models/subject/bhattacharyya/training_protocol.cpp): a recording
// per session, per trial a blank, the fixation and the imagery.
Session bhattacharyya_session(const scenario::Scenario& sc) {
  const auto& p = sc.bhattacharyya.protocol;
  return {.seconds = p.lead_in + static_cast<double>(p.trials_per_session) * (p.blank + p.fixation + p.imagery) + p.tail,
          .per_subject = static_cast<double>(p.sessions),
          .keys = {"protocol.trials_per_session", "protocol.sessions"}};
}

// A count ("10000") or a length ("2042", "87.5") in a term's description.
std::string count(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}
std::string length(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The terms of an estimate, built per experiment.
class Builder {
 public:
  Builder(const scenario::Scenario& sc, std::size_t threads)
      : sc_(sc),
        subjects_(static_cast<double>(sc.subjects.count)),
        channels_(static_cast<double>(sc.eeg.channels.size())),
        rate_(static_cast<double>(sc.eeg.sampling_rate)),
        threads_(static_cast<double>(std::max<std::size_t>(1, threads))) {}

  // The EDF+ recordings of a synth experiment and its text outputs.
  void synth(const Session& s, const Figures& f) {
    const double recordings = subjects_ * s.per_subject;
    const std::vector<std::string> keys = concat({"subjects.count", "eeg.channels", "eeg.sampling_rate"}, s.keys);
    if (sc_.eeg.edf) {
      const double records = std::ceil(s.seconds - 1e-6);  // whole records of 1 s, the last one padded
      const double samples = records * channels_ * rate_ * 2;
      add(Resource::kDisk,
          "EDF recordings: " + count(recordings) + " x " + count(channels_) + " channels x " + count(rate_) + " Hz x " + length(s.seconds) +
              " s x 2 bytes",
          recordings * (256 * (channels_ + 2) + samples + records * kEdfAnnotationSlotBytes), keys);
      // While a recording is closed its samples are on disk twice: <edf>.samples.part and the file being composed.
      add(Resource::kDisk, "the samples of the recording being closed (<edf>.samples.part)", samples, keys);
    }
    const double events = recordings * s.seconds * f.per_recorded_second;
    text_outputs(events + recordings * f.per_recording, events, f.event_line, "second of recording", keys);
  }

  // The recordings an evaluation or a calibration holds in memory, `parallel`: one per subject
  // in flight on the worker threads (else one at a time).
  void recordings_in_memory(const Session& s, const Figures& f, bool parallel) {
    const double at_once = parallel ? std::min(threads_, subjects_) : 1.0;
    add(Resource::kMemory,
        "recordings held to calibrate or evaluate on: " + count(at_once) + " at once (-j) x " + count(channels_) + " channels x " + count(rate_) +
            " Hz x " + length(s.seconds) + " s x 8 bytes x " + length(f.copies) + " (the recording, its filtered copies and epochs)",
        at_once * channels_ * rate_ * s.seconds * 8 * f.copies, concat(concat({"eeg.sampling_rate", "eeg.channels"}, s.keys), {"subjects.count"}));
  }

  // An evaluation's text outputs, per subject.
  void evaluation_outputs(const Figures& f) { text_outputs(subjects_ * f.per_recording, 0, 0, "subject", {"subjects.count"}); }

  // A closed loop's text outputs: `units` movements / meals / runs.
  void loop_outputs(double units, const std::string& unit, const Figures& f, const std::vector<std::string>& keys) {
    text_outputs(units * f.per_unit, units * f.per_unit, f.event_line, unit, keys);
  }

  // trace.csv: written at the end, so held in memory too.
  void trace(double units, const std::string& unit, double traced_seconds, double row_bytes, const std::vector<std::string>& keys) {
    if (!sc_.trace.enabled) return;
    const double bytes = units * traced_seconds / sc_.trace.every * row_bytes;
    const std::string what = "trace.csv: " + count(units) + " " + unit + "s x " + length(traced_seconds) + " s / trace.every " + length(sc_.trace.every) +
                             " s x " + length(row_bytes) + " bytes";
    const std::vector<std::string> all = concat({"trace.enabled", "trace.every"}, keys);
    add(Resource::kDisk, what, bytes, all);
    add(Resource::kMemory, what + ", held until written", bytes, all);
  }

  void add(Resource r, std::string what, double bytes, std::vector<std::string> keys) {
    if (bytes > 0) terms_.push_back({.resource = r, .what = std::move(what), .bytes = bytes, .keys = std::move(keys)});
  }

  ResourceEstimate take() { return {std::move(terms_)}; }

 private:
  // events.jsonl and the other text files: on disk, and in memory until written (the event log
  // as records, then as text; the rest as text).
  void text_outputs(double bytes, double event_bytes, double event_line, const std::string& unit, const std::vector<std::string>& keys) {
    add(Resource::kDisk, "events.jsonl, trials.csv, metrics.json at their measured bytes per " + unit, bytes, keys);
    const double records = event_line > 0 ? event_bytes / event_line : 0;
    add(Resource::kMemory, records > 0 ? "the outputs held until written (" + count(records) + " event records and the text)" : "the outputs held until written",
        bytes + records * kEventRecordBytes, keys);
  }

  const scenario::Scenario& sc_;
  double subjects_, channels_, rate_, threads_;
  std::vector<ResourceTerm> terms_;
};

bool any_real_decoder(const scenario::rakshit2020::OnlineConfig& online) {
  using scenario::rakshit2020::DecoderFamily;
  for (const DecoderFamily f : {DecoderFamily::kSsvep, DecoderFamily::kMi, DecoderFamily::kP300, DecoderFamily::kErrp}) {
    if (scenario::rakshit2020::decoder_source(online, f) != scenario::rakshit2020::DecoderSource::kOracle) return true;
  }
  return false;
}

// An override from the environment, or nullopt when the variable is not set.
std::optional<ResourceLimit> limit_from_environment(const char* variable) {
  const char* text = std::getenv(variable);
  if (text == nullptr || *text == '\0') return std::nullopt;
  const std::string_view s(text);
  std::uint64_t bytes = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), bytes);
  if (error != std::errc{} || end != s.data() + s.size()) {
    throw scenario::ScenarioError(scenario::Origin{"environment", 0, 0}, variable, "a whole number of bytes", "'" + std::string(s) + "'");
  }
  return ResourceLimit{.bytes = static_cast<double>(bytes), .description = std::string("set by ") + variable, .basis = "", .overridden = true};
}

// MemAvailable of /proc/meminfo (Linux 3.14+: what can be given without swapping, page cache
// included), else the free pages of sysconf.
ResourceLimit available_memory() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    double kib = 0;
    if (std::sscanf(line.c_str(), "MemAvailable: %lf kB", &kib) == 1) {
      return {.bytes = kib * 1024, .description = "of memory available", .basis = "MemAvailable in /proc/meminfo", .overridden = false};
    }
  }
  const long pages = ::sysconf(_SC_AVPHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) {
    return {.bytes = static_cast<double>(pages) * static_cast<double>(page), .description = "of memory available", .basis = "free physical pages", .overridden = false};
  }
  return {.bytes = std::numeric_limits<double>::infinity(), .description = "of memory (unknown)", .basis = "", .overridden = false};
}

// The space available to the user on the file system that will hold `out_dir`: its nearest
// existing ancestor's.
ResourceLimit available_disk(const std::filesystem::path& out_dir) {
  std::error_code error;
  std::filesystem::path p = std::filesystem::absolute(out_dir, error);
  if (error) p = out_dir;
  while (!p.empty() && !std::filesystem::exists(p, error) && p != p.parent_path()) p = p.parent_path();
  if (p.empty()) p = ".";
  const std::filesystem::space_info space = std::filesystem::space(p, error);
  if (error) return {.bytes = std::numeric_limits<double>::infinity(), .description = "free (unknown)", .basis = "", .overridden = false};
  return {.bytes = static_cast<double>(space.available), .description = "free under " + p.string(), .basis = "", .overridden = false};
}

}  // namespace

double ResourceEstimate::total(Resource resource) const {
  double sum = 0;
  for (const ResourceTerm& t : terms)
    if (t.resource == resource) sum += t.bytes;
  return sum;
}

const ResourceTerm* ResourceEstimate::largest(Resource resource) const {
  const ResourceTerm* best = nullptr;
  for (const ResourceTerm& t : terms)
    if (t.resource == resource && (best == nullptr || t.bytes > best->bytes)) best = &t;
  return best;
}

ResourceEstimate estimate_resources(const scenario::Scenario& sc, std::size_t threads) {
  Builder b(sc, threads);
  const double subjects = static_cast<double>(sc.subjects.count);
  // Every run: scenario.resolved.yaml (4.5 to 5.1 kB) and the fixed part of metrics.json.
  b.add(Resource::kDisk, "scenario.resolved.yaml and the summary of metrics.json", kFixedOutputBytes, {"experiment"});
  switch (sc.experiment) {
    case Experiment::kSynth:
      b.synth(rakshit_session(sc), kRakshitSynth);
      break;
    case Experiment::kHa2021Synth:
      b.synth(ha2021_session(sc), kHa2021Synth);
      break;
    case Experiment::kBhattacharyyaSynth:
      b.synth(bhattacharyya_session(sc), kBhattacharyyaSynth);
      break;
    case Experiment::kDecoders:
      b.recordings_in_memory(rakshit_session(sc), kRakshitDecoders, true);
      b.evaluation_outputs(kRakshitDecoders);
      break;
    case Experiment::kHa2021Offline:
      b.recordings_in_memory(ha2021_session(sc), kHa2021Offline, true);
      b.evaluation_outputs(kHa2021Offline);
      break;
    case Experiment::kBhattacharyyaOffline:
      b.recordings_in_memory(bhattacharyya_session(sc), kBhattacharyyaOffline, false);  // one subject, one session at a time
      b.evaluation_outputs(kBhattacharyyaOffline);
      break;
    case Experiment::kClosedLoop: {
      const auto& r = sc.rakshit2020;
      // Calibrated decoders unless every family is an oracle twin. A cached calibration needs no
      // recording, but whether the cache holds it is not known before the run: counted.
      if (any_real_decoder(r.online)) b.recordings_in_memory(rakshit_session(sc), kRakshitClosedLoop, true);
      const double movements = subjects * static_cast<double>(r.task.trials) * static_cast<double>(r.task.links.size());
      const std::vector<std::string> keys{"subjects.count", "task.trials", "task.links"};
      b.loop_outputs(movements, "movement of a link", kRakshitClosedLoop, keys);
      b.trace(movements, "movement", kClosedLoopTracedSeconds, kClosedLoopTraceRowBytes, keys);
      break;
    }
    case Experiment::kHa2021Meal: {
      if (sc.ha2021.online.source == "real") b.recordings_in_memory(ha2021_session(sc), kHa2021Meal, false);
      const double meals = subjects * static_cast<double>(sc.ha2021.meal.meals);
      const std::vector<std::string> keys{"subjects.count", "meal.meals"};
      b.loop_outputs(meals, "meal", kHa2021Meal, keys);
      b.trace(meals, "meal", kMealTracedSeconds, kMealTraceRowBytes, keys);
      break;
    }
    case Experiment::kBhattacharyyaOnline: {
      const bool real = sc.bhattacharyya.online.decoder != "oracle";
      if (real) b.recordings_in_memory(bhattacharyya_session(sc), kBhattacharyyaOnline, false);
      b.loop_outputs(subjects * static_cast<double>(sc.bhattacharyya.online.runs_per_subject), "run",
                     real ? kBhattacharyyaOnline : kBhattacharyyaOnlineOracle, {"subjects.count", "online.runs_per_subject"});
      break;
    }
    case Experiment::kPlantStep:
    case Experiment::kBhattacharyyaPlanner:
    case Experiment::kRealismBenchmarks:
      break;  // fixed sizes (a step response, a plan, the benchmark protocols): the fixed outputs only
  }
  return b.take();
}

ResourceLimits resource_limits(const std::filesystem::path& out_dir) {
  ResourceLimits limits;
  if (auto env = limit_from_environment("BCISIM_DISK_LIMIT_BYTES")) limits.disk = *env;
  else limits.disk = available_disk(out_dir);
  if (auto env = limit_from_environment("BCISIM_MEMORY_LIMIT_BYTES")) limits.memory = *env;
  else limits.memory = available_memory();
  return limits;
}

KeyLocator locate_keys_in(const std::filesystem::path& scenario_file, const std::vector<std::string>& set_overrides) {
  // The tree load_scenario read (the file, its `extends`, the --set options), kept for the lookups.
  auto tree = std::make_shared<scenario::Tree>(scenario::load_document(scenario_file));
  scenario::apply_overrides(*tree, set_overrides);
  return [tree](std::string_view key) { return scenario::origin_of_key(*tree, key); };
}

std::string format_bytes(double bytes) {
  if (std::isinf(bytes)) return "unlimited";
  if (bytes < 1000) return count(bytes) + " bytes";
  static constexpr const char* kUnits[] = {"kB", "MB", "GB", "TB", "PB", "EB", "ZB", "YB"};
  double v = bytes / 1000;
  std::size_t u = 0;
  while (v >= 999.95 && u + 1 < std::size(kUnits)) {
    v /= 1000;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, kUnits[u]);
  return buf;
}

void check_resources(const scenario::Scenario& sc, const ResourceEstimate& estimate, const ResourceLimits& limits, const KeyLocator& locate) {
  std::vector<scenario::ScenarioError> errors;
  for (const Resource r : {Resource::kDisk, Resource::kMemory}) {
    const bool disk = r == Resource::kDisk;
    const double total = estimate.total(r);
    const ResourceLimit& limit = disk ? limits.disk : limits.memory;
    if (!(total > limit.bytes)) continue;
    // The terms, largest first, each with its figure; then the keys of the largest, which the
    // error is located at (its first key).
    // Terms below 0.1 % of the total (the fixed outputs beside 590 GB of EDF) are left out of the
    // message, not out of the total.
    std::vector<const ResourceTerm*> terms;
    for (const ResourceTerm& t : estimate.terms)
      if (t.resource == r && t.bytes >= 1e-3 * total) terms.push_back(&t);
    std::stable_sort(terms.begin(), terms.end(), [](const ResourceTerm* a, const ResourceTerm* b) { return a->bytes > b->bytes; });
    const ResourceTerm& driver = *terms.front();
    std::string found = "an estimated " + format_bytes(total) + (disk ? " of files (" : " of memory (");
    for (std::size_t i = 0; i < terms.size(); ++i) found += (i ? "; " : "") + terms[i]->what + " = " + format_bytes(terms[i]->bytes);
    found += "; driven by ";
    for (std::size_t i = 0; i < driver.keys.size(); ++i) found += (i ? ", " : "") + driver.keys[i];
    found += "); nothing was written";
    std::string expected = std::string(disk ? "a run whose files fit in the " : "a run that fits in the ") + format_bytes(limit.bytes) + " " + limit.description;
    if (!limit.overridden) {
      expected += " (" + (limit.basis.empty() ? std::string() : limit.basis + "; ") +
                  (disk ? "BCISIM_DISK_LIMIT_BYTES" : "BCISIM_MEMORY_LIMIT_BYTES") + " sets another limit)";
    }
    const std::string& key = driver.keys.front();
    const scenario::Origin where = locate ? locate(key) : scenario::Origin{"scenario '" + sc.name + "'", 0, 0};
    errors.emplace_back(where, key, expected, found);
  }
  if (errors.size() == 1) throw errors.front();
  if (!errors.empty()) throw scenario::ScenarioError::combined(errors);
}

}  // namespace bcisim::run
