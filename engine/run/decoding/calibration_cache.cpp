#include "engine/run/decoding/calibration_cache.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "engine/kernel/hash.hpp"
#include "engine/run/file_digest.hpp"
#include "engine/scenario/scenario.hpp"

namespace bcisim::run {
namespace {

// Bump kCalibrationCacheFormat (the header) when a change of the decoders or of the calibration
// makes cached models stale although the scenario keys are the same, or when the entry's layout
// changes. 4: MI models carry the eq. (1) screening; 5: and their sampling rate; 6: entries carry
// their key and the SHA-256 of their content.

// The i-th line (from 1) of a text, "" past its end.
std::string line_of(const std::string& text, std::size_t i) {
  std::istringstream in(text);
  std::string line;
  for (std::size_t k = 0; k < i; ++k)
    if (!std::getline(in, line)) return "";
  return line;
}

// A key line as it is shown in a one-line message: at most 60 characters, no control characters.
std::string shown(std::string line) {
  if (line.size() > 60) line = line.substr(0, 57) + "...";
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return "\"" + line + "\"";
}

// Where two keys part: "first difference at key line L: "<stored>" here, "<wanted>" expected".
std::string key_difference(const std::string& stored, const std::string& wanted) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < stored.size() && i < wanted.size() && stored[i] == wanted[i]; ++i)
    if (stored[i] == '\n') ++line;
  return "first difference at key line " + std::to_string(line) + ": " + shown(line_of(stored, line)) + " here, " +
         shown(line_of(wanted, line)) + " expected";
}

// What makes an entry untrustworthy, or "" when it is sound; `content` is set when it is sound.
std::string check_entry(const std::string& bytes, const std::string& key, nlohmann::json& content) {
  nlohmann::json entry;
  try {
    entry = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::parse_error& e) {
    // The parser stops at the end of the input for a file cut short (a full disk, a copy
    // interrupted): say truncated then, and where it failed otherwise.
    if (e.byte >= bytes.size()) return "truncated (" + std::to_string(bytes.size()) + " bytes, the JSON is incomplete)";
    return "not JSON (parse error at byte " + std::to_string(e.byte) + " of " + std::to_string(bytes.size()) + ")";
  } catch (const nlohmann::json::exception& e) {
    // Valid syntax the parser still refuses, e.g. a number beyond a double ("1e999": out_of_range
    // 406; found by tests/fuzz/fuzz_calibration_cache).
    return std::string("not JSON nlohmann reads (") + e.what() + ")";
  }
  if (!entry.is_object()) return std::string("not a calibration cache entry (a JSON ") + entry.type_name() + ", not an object)";
  const auto format = entry.find("format");
  if (format == entry.end()) return "old format without checksum (written before format " + std::to_string(kCalibrationCacheFormat) + ")";
  if (!format->is_number_integer() || format->get<std::int64_t>() != kCalibrationCacheFormat) {
    return "format " + format->dump() + ", this bcisim reads format " + std::to_string(kCalibrationCacheFormat);
  }
  for (const char* field : {"key", "sha256"}) {
    if (!entry.contains(field) || !entry[field].is_string()) return std::string("malformed entry (no string \"") + field + "\")";
  }
  if (!entry.contains("content")) return "malformed entry (no \"content\")";
  // The checksum is over the content's dump: nlohmann::json sorts object keys and prints numbers
  // in their shortest round-trip form, so parsing and dumping gives back the bytes written.
  if (sha256_hex(entry["content"].dump()) != entry["sha256"].get<std::string>()) return "checksum mismatch (content damaged)";
  const std::string stored = entry["key"].get<std::string>();
  if (stored != key) return "made for another key (" + key_difference(stored, key) + "; copied, renamed or a hash collision)";
  content = std::move(entry["content"]);
  return "";
}

}  // namespace

std::string cache_key(const scenario::Scenario& sc, std::uint64_t index, const std::string& model) {
  // The scenario reduced to the sections that feed the calibration (the resolved YAML of a
  // default scenario carrying them), then the model, the subject and the format.
  scenario::Scenario k;
  k.name = "calibration";
  k.seed = sc.seed;
  k.eeg = sc.eeg;
  k.subjects = sc.subjects;
  k.rakshit2020.calibration = sc.rakshit2020.calibration;
  k.rakshit2020.decoders = sc.rakshit2020.decoders;
  k.rakshit2020.online.window = sc.rakshit2020.online.window;
  k.rakshit2020.online.hop = sc.rakshit2020.online.hop;
  k.rakshit2020.online.erp_false_positive_rate = sc.rakshit2020.online.erp_false_positive_rate;
  k.rakshit2020.person.crossing_erps = sc.rakshit2020.person.crossing_erps;
  return scenario::resolved_yaml(k) + "\nfamily: " + model + "\nsubject: " + std::to_string(index) +
         "\nformat: " + std::to_string(kCalibrationCacheFormat) + "\n";
}

std::filesystem::path cache_file(const std::filesystem::path& dir, const scenario::Scenario& sc, std::uint64_t index,
                                 const std::string& model) {
  // The name only spreads the entries; the key inside the entry is what identifies it.
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(kernel::fnv1a64(cache_key(sc, index, model))));
  return dir / (model + "_s" + std::to_string(index) + "_" + hash + ".json");
}

void report_cache_fault(const std::filesystem::path& file, const std::string& what) {
  // One write of the whole line, so that lines of subjects calibrated on parallel threads do not interleave.
  const std::string line = "bcisim: calibration cache: " + file.string() + ": " + what + "; recalibrating\n";
  std::fputs(line.c_str(), stderr);
}

std::optional<nlohmann::json> read_cached(const std::filesystem::path& file, const std::string& key) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return std::nullopt;  // not calibrated yet: nothing to say
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    report_cache_fault(file, "cannot be read");
    return std::nullopt;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json content;
  if (const std::string fault = check_entry(bytes, key, content); !fault.empty()) {
    report_cache_fault(file, fault);  // a damaged or foreign entry is recomputed, never trusted
    return std::nullopt;
  }
  return content;
}

void write_cached(const std::filesystem::path& file, const std::string& key, const nlohmann::json& content) {
  const nlohmann::json entry{{"format", kCalibrationCacheFormat}, {"key", key}, {"sha256", sha256_hex(content.dump())}, {"content", content}};
  std::error_code error;
  std::filesystem::create_directories(file.parent_path(), error);
  // A name of this process's own: the points of a sweep, and the tasks of an array job on many
  // hosts sharing one cache folder, may write the same entry at once. Each writes whole bytes
  // (the same ones: a calibration is deterministic) under its own name and renames it over the
  // entry, an atomic replacement, so a reader sees the old file or a new one, never half of one.
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  static std::atomic<unsigned> writes{0};  // and of this thread's own within the process
  const std::filesystem::path temp =
      file.string() + ".partial." + host + "." + std::to_string(::getpid()) + "." + std::to_string(writes.fetch_add(1));
  {
    std::ofstream out(temp, std::ios::binary);
    if (!out) return;
    out << entry.dump() << '\n';
    out.close();
    if (!out) {
      std::filesystem::remove(temp, error);
      return;
    }
  }
  std::filesystem::rename(temp, file, error);
  if (error) std::filesystem::remove(temp, error);
}

std::filesystem::path default_calibration_cache() {
  if (const char* env = std::getenv("BCISIM_CACHE_DIR"); env != nullptr && *env != '\0') return env;
  return std::filesystem::path("results") / ".calibration_cache";
}

}  // namespace bcisim::run
