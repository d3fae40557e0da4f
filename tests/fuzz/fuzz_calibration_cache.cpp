// Fuzz harness: the calibration cache reader (engine/run/decoding/calibration_cache.hpp).
//
// The input is the bytes of one cache entry, read for a fixed key. Contract: read_cached returns
// content only for an entry that is whole and right, which the harness checks on its own: the
// input parses as a JSON object of the current format, made for this key, whose "sha256" is the
// SHA-256 of its content's dump, and what is returned is that content. Anything else gives
// nullopt (the run recalibrates). Nothing escapes, nothing is written.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/file_digest.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

constexpr std::string_view kKey = "name: calibration\nfamily: mi\nsubject: 3\n";

// The harness's own judgement of an entry, written from the documented format.
bool trustworthy(std::string_view bytes, nlohmann::json& content) {
  const nlohmann::json entry = nlohmann::json::parse(bytes, nullptr, /*allow_exceptions=*/false);
  if (!entry.is_object()) return false;
  const auto format = entry.find("format");
  const auto key = entry.find("key");
  const auto sha = entry.find("sha256");
  const auto stored = entry.find("content");
  if (format == entry.end() || key == entry.end() || sha == entry.end() || stored == entry.end()) return false;
  if (!format->is_number_integer() || format->get<std::int64_t>() != bcisim::run::kCalibrationCacheFormat) return false;
  if (!key->is_string() || key->get<std::string>() != kKey) return false;
  if (!sha->is_string() || sha->get<std::string>() != bcisim::run::sha256_hex(stored->dump())) return false;
  content = *stored;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  using bcisim::fuzz::require;
  static const fs::path dir = bcisim::fuzz::scratch_dir("calibration-cache");
  const fs::path file = dir / "mi_s3_0123456789abcdef.json";
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  bcisim::fuzz::write_bytes(file, bytes);
  try {
    const auto read = bcisim::run::read_cached(file, std::string(kKey));
    nlohmann::json expected;
    const bool ok = trustworthy(bytes, expected);
    require(read.has_value() == ok, ok ? "a whole, right entry is read" : "a damaged, truncated or foreign entry is refused",
            std::string(bytes.substr(0, 200)));
    if (ok) require(*read == expected, "what is read is the entry's content");
  } catch (const std::exception& e) {
    bcisim::fuzz::violated("nothing escapes read_cached", e.what());
  }
  bcisim::fuzz::require_nothing_written(dir, {file.filename().string()});
  return 0;
}
