// Fuzz harness: the EDF / EDF+ reader (eeg_synth/edf_reader.hpp).
//
// Contract: read_edf either returns a recording that is consistent with itself, or throws
// std::runtime_error whose message starts with "read_edf: <the file>"; nothing else escapes, no
// crash, no sanitizer report (an overflowing size computation is a UBSan report), no allocation
// beyond what the file's own size justifies (libFuzzer's -rss_limit_mb and -malloc_limit_mb
// catch a header that announces terabytes), and nothing is written. Consistent means: one data
// row per ordinary signal, as many samples as records times samples per record, finite
// physical values, annotations with finite onsets.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "eeg_synth/edf_reader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  using bcisim::fuzz::require;
  static const fs::path dir = bcisim::fuzz::scratch_dir("edf");
  const fs::path file = dir / "fuzzed.edf";
  bcisim::fuzz::write_bytes(file, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const bcisim::eeg::EdfRecording rec = bcisim::eeg::read_edf(file);
    require(rec.data.rows() == static_cast<Eigen::Index>(rec.ordinary_signals.size()), "one data row per ordinary signal");
    require(rec.digital.rows() == rec.data.rows() && rec.digital.cols() == rec.data.cols(), "digital and physical data have one shape");
    if (!rec.ordinary_signals.empty()) {
      const auto& first = rec.signals.at(static_cast<std::size_t>(rec.ordinary_signals.front()));
      require(rec.data.cols() == first.samples_per_record * rec.record_count, "samples = records x samples per record");
    }
    require(rec.data.allFinite(), "physical values are finite");
    require(std::isfinite(rec.fs_hz) && rec.fs_hz >= 0.0, "the sampling rate is finite");
    for (const auto& a : rec.annotations)
      require(std::isfinite(a.onset_s) && std::isfinite(a.duration_s), "annotations have finite onsets and durations");
  } catch (const std::runtime_error& e) {
    require(std::string_view(e.what()).starts_with("read_edf: ") && std::string_view(e.what()).find(file.string()) != std::string_view::npos,
            "a read error names the file", e.what());
  } catch (const std::exception& e) {
    bcisim::fuzz::violated("only std::runtime_error escapes read_edf", e.what());
  }
  bcisim::fuzz::require_nothing_written(dir, {"fuzzed.edf"});
  return 0;
}
