#pragma once
// A small EDF/EDF+ reader: enough to re-read bcisim's own recordings (tests, `bcisim evaluate`
// on a saved session) and plain EDF+C files with one sampling rate for all ordinary signals.
// References as in edf_writer.hpp (EDF 1992; EDF+ 2003, sections "EDF+ 2.x.y").
// Not supported (rejected with a message): EDF+D (discontinuous) files, ordinary signals with
// different samples per record.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bcisim::eeg {

struct EdfSignalHeader {
  std::string label, transducer, physical_dimension, prefiltering;
  double physical_min = 0.0, physical_max = 0.0;
  int digital_min = 0, digital_max = 0;
  std::int64_t samples_per_record = 0;
};

struct EdfAnnotation {
  double onset_s = 0.0;     // from the start of the recording
  double duration_s = 0.0;  // 0 when the TAL has no duration field
  std::string text;
  std::int64_t record = 0;  // data record it was stored in
};

struct EdfRecording {
  // Main header fields, trailing spaces removed (EDF 1992; EDF+ 2.1.1).
  std::string version, patient_id, recording_id, start_date, start_time, reserved;
  std::int64_t header_bytes = 0;
  std::int64_t record_count = 0;
  double record_duration_s = 0.0;
  std::vector<EdfSignalHeader> signals;     // all signals, "EDF Annotations" included
  std::vector<int> ordinary_signals;         // indices into signals of the non-annotation ones
  double fs_hz = 0.0;                         // of the ordinary signals
  Eigen::MatrixXd data;                       // ordinary signals x samples, physical units
  Eigen::Matrix<std::int16_t, Eigen::Dynamic, Eigen::Dynamic> digital;  // same shape, raw
  std::vector<double> record_onsets_s;        // from the time-keeping TALs (EDF+ 2.2.4)
  std::vector<EdfAnnotation> annotations;     // in file order
};

// Reads the whole file. Throws std::runtime_error naming the file and the offending field.
EdfRecording read_edf(const std::filesystem::path& path);

}  // namespace bcisim::eeg
