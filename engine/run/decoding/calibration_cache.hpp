#pragma once
// The calibration cache: a subject's calibrated decoder models on disk, so that the closed loop
// and sweeps do not recalibrate what an earlier run calibrated. One JSON file per subject and
// model, named by a hash of everything that shapes the model (the key: the scenario reduced to
// the sections that feed the calibration, the subject, the model, the format), written atomically.
//
// An entry is one JSON object
//   {"content": <what the caller stored: the decoder's "model", its "erp_threshold"...>,
//    "format": N, "key": "<the key, in full>", "sha256": "<SHA-256 of content.dump()>"}
// so that an entry is trusted only when it is whole (it parses), undamaged (the checksum of its
// content matches: a bit flip that leaves valid JSON is still caught) and made for the key it is
// read for (the file name is only a 64-bit hash: a copied or renamed file, or a collision, would
// otherwise hand one subject another's model). Anything else is reported on stderr, one line
//   bcisim: calibration cache: <file>: <what is wrong>; recalibrating
// and read as absent, so the caller recalibrates and overwrites the entry.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/scenario/scenario_config.hpp"

namespace bcisim::run {

// The entry format written and read; entries of any other format (or of none: those written
// before the checksums, format 5 and older) are recalibrated.
inline constexpr int kCalibrationCacheFormat = 6;

// The key of a subject's model: everything that shapes it, as text (several hundred lines of
// resolved YAML). `model`: the family's name, or "<family>-reference-<key>" etc. for another method.
std::string cache_key(const scenario::Scenario& scenario, std::uint64_t index, const std::string& model);
// The entry's file under `dir`: <model>_s<index>_<FNV-1a 64 of the key>.json.
std::filesystem::path cache_file(const std::filesystem::path& dir, const scenario::Scenario& scenario, std::uint64_t index,
                                 const std::string& model);
// The content stored for `key`, or nullopt when the file is absent (silently) or cannot be
// trusted: unreadable, truncated or not JSON, another format, a checksum mismatch, made for
// another key (each reported on stderr, one line naming the file and the fault).
std::optional<nlohmann::json> read_cached(const std::filesystem::path& file, const std::string& key);
// Stores `content` for `key`, written to a temporary name and renamed, so a killed run never
// leaves half a model; a cache that cannot be written (read-only folder) is not an error: the run
// just calibrates next time.
void write_cached(const std::filesystem::path& file, const std::string& key, const nlohmann::json& content);
// One line on stderr, "bcisim: calibration cache: <file>: <what>; recalibrating", for a fault
// the caller finds in an entry read_cached trusted (a model its decoder cannot load).
void report_cache_fault(const std::filesystem::path& file, const std::string& what);
// The cache folder: $BCISIM_CACHE_DIR if set, else results/.calibration_cache under the working folder.
std::filesystem::path default_calibration_cache();

}  // namespace bcisim::run
