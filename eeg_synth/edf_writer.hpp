#pragma once
// EDF+C (continuous) writer for simulated recordings (DESIGN.md, "Programs and files": optional
// eeg.edf).
//
// Format references: B. Kemp et al., "A simple format for exchange of digitized polygraphic
// recordings", EEG Clin. Neurophysiol. 82 (1992) 391-393 (EDF); B. Kemp, J. Olivan, "European
// data format 'plus' (EDF+)", Clin. Neurophysiol. 114 (2003) 1755-1761, sections cited as
// "EDF+ 2.x.y" (https://www.edfplus.info/specs/edfplus.html).
//
// Layout written: a 256-byte main header, 256 bytes per signal (the EEG channels, then one
// "EDF Annotations" signal), then data records of record_duration_s each. Every record carries,
// per channel, fs * record_duration_s little-endian int16 samples and, in the annotation signal,
// the time-keeping TAL "+<record start>\x14\x14\x00" followed by one TAL
// "+<onset>[\x15<duration>]\x14<text>\x14\x00" per annotation whose onset falls in that record.
//
// Why the records are composed at close(): the annotation signal's size per record is fixed in
// the header, but annotations arrive at any time, often after their record's samples (a stimulus
// whose duration is known only when it ends). The writer therefore streams the digital samples
// to "<path>.samples.part", keeps the (small) annotations in memory, and at close() writes
// header + records to "<path>.part" with an annotation field exactly as large as the fullest
// record needs, then renames it to <path>. Memory stays bounded by one record of samples, every
// annotation sits in the record containing its onset (a TAL's onset is relative to the file
// start, EDF+ 2.2.2, so readers collect TALs from all records; the onset's record is the
// conventional place), and an interrupted run never leaves a file that looks complete
// (DESIGN.md, "Programs and files"): destroying a writer that was not closed removes its
// temporary files and writes nothing.
//
// Determinism: no wall clock. Start date and time come from the options (default 01-JAN-2000
// 00.00.00); the same inputs give byte-identical files.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/kernel/time.hpp"

namespace bcisim::eeg {

// Calendar start of the recording (EDF+ 2.1.3: the 'startdate' and 'starttime' fields and the
// 'Startdate dd-MMM-yyyy' subfield of the recording identification). EDF's two-digit year covers 1985-2084 only.
struct EdfStartTime {
  int year = 2000, month = 1, day = 1;
  int hour = 0, minute = 0, second = 0;
};

struct EdfOptions {
  // Physical range in microvolts shared by all EEG channels; samples outside it are clipped to
  // the digital extremes (and counted). +-3200 uV is ~100x scalp EEG and keeps a step of
  // 6400 uV / 65535 = 0.098 uV, below any amplifier's noise floor.
  double physical_min_uv = -3200.0;
  double physical_max_uv = 3200.0;
  // Seconds per data record; fs_hz * record_duration_s must be a whole number of samples.
  double record_duration_s = 1.0;
  // Local patient identification subfields (EDF+ 2.1.3): code, sex (F/M/X), birthdate
  // (dd-MMM-yyyy or X), name. "X" means unknown; spaces inside a subfield become '_'.
  std::string patient_code = "X";
  std::string patient_sex = "X";
  std::string patient_birthdate = "X";
  std::string patient_name = "X";
  // Local recording identification subfields (EDF+ 2.1.3) after "Startdate dd-MMM-yyyy":
  // hospital administration code, technician, equipment.
  std::string recording_admin_code = "X";
  std::string technician = "X";
  std::string equipment = "bcisim";
  EdfStartTime start;
  // Per-channel header texts (EDF 1992; EDF+ 2.1.3). label_prefix is prepended to
  // every channel name: EDF+ 2.1.3 recommends "EEG " ("EEG Fpz"); the default keeps the bare
  // 10-20 name, which is what MNE and montage files match on.
  std::string label_prefix;
  std::string transducer = "simulated AgAgCl electrode";
  std::string prefiltering;
};

class EdfWriter {
 public:
  // Opens "<path>.samples.part" for streaming. Throws std::invalid_argument for bad options
  // (labels longer than 16 characters or not printable ASCII, fs * record duration not whole,
  // empty physical range, start outside 1985-2084, ...) and std::runtime_error if the
  // temporary file cannot be created.
  EdfWriter(std::filesystem::path path, std::vector<std::string> channel_labels, double fs_hz,
            EdfOptions options = {});
  ~EdfWriter();
  EdfWriter(const EdfWriter&) = delete;
  EdfWriter& operator=(const EdfWriter&) = delete;

  // Appends a block (channels x n, microvolts; the generator's block format). Values are
  // quantised to int16 with the header's linear scaling (error <= half a step); values outside
  // the physical range are clipped and counted. Throws std::invalid_argument on a shape mismatch
  // or a NaN sample (the writer is then unchanged), std::runtime_error on an I/O failure. No
  // allocation: samples go into a preallocated record buffer, full records to the stream.
  void append(const Eigen::Ref<const Eigen::MatrixXd>& block);

  // Annotation at onset_s seconds from the start of the recording, lasting duration_s (0 = no
  // duration field, EDF+ 2.2.2), e.g. "ssvep f=7". May be called at any time before close(),
  // for any onset; it is stored in the record that contains the onset (records before the first
  // or after the last: the first or the last record). Times are rounded to whole nanoseconds.
  // Throws std::invalid_argument if a time is not finite, onset < 0, duration < 0, or the text
  // contains the TAL delimiters 0x00, 0x14, 0x15 (EDF+ 2.2.2).
  void add_annotation(double onset_s, double duration_s, std::string text);
  void add_annotation(kernel::Time onset, kernel::Time duration, std::string text);

  // Pads the last record with physical 0 uV, writes the header with the final record count and
  // all records, renames the result to the target path. Throws std::runtime_error on an I/O
  // failure (the target is then not created) and std::logic_error if annotations were added but
  // no sample was ever appended (an EDF+ annotation needs a data record to live in). Idempotent.
  void close();

  bool closed() const { return closed_; }
  std::int64_t samples_appended() const { return samples_appended_; }  // per channel, unpadded
  std::int64_t samples_clipped() const { return samples_clipped_; }    // channel-samples
  std::int64_t samples_per_record() const { return samples_per_record_; }
  // The values written in the header (after formatting into 8 characters) and used for scaling.
  double physical_min_uv() const { return physical_min_uv_; }
  double physical_max_uv() const { return physical_max_uv_; }
  // One digital step in microvolts: (physical max - min) / (32767 - (-32768)).
  double step_uv() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  // close()'s parts.
  struct RecordAnnotations {
    std::vector<std::string> tals;  // per record
    std::size_t bytes = 0;          // of each record's annotation slot
  };
  void pad_last_record();
  RecordAnnotations record_annotations(std::int64_t n_records) const;
  std::string header_text(std::int64_t n_records, std::size_t annotation_bytes) const;
  void write_file(const std::string& header, const RecordAnnotations& annotations, std::int64_t n_records);

  struct Annotation {
    std::int64_t onset_ns;
    std::int64_t duration_ns;
    std::string text;
    std::int64_t seq;  // insertion order: ties in onset keep the order they were added
  };

  void flush_record();
  void discard_temporaries() noexcept;

  std::filesystem::path path_;
  std::filesystem::path samples_path_;
  std::filesystem::path part_path_;
  std::vector<std::string> labels_;
  double fs_hz_;
  EdfOptions options_;
  std::int64_t samples_per_record_ = 0;
  std::int64_t record_duration_ns_ = 0;
  std::string record_duration_text_;
  std::string physical_min_text_;
  std::string physical_max_text_;
  double physical_min_uv_ = 0.0;
  double physical_max_uv_ = 0.0;
  std::ofstream samples_;
  std::vector<char> record_bytes_;  // one record of samples, little-endian int16, channel-major
  std::int64_t fill_ = 0;            // samples of the current record already filled
  std::int64_t records_flushed_ = 0;
  std::int64_t samples_appended_ = 0;
  std::int64_t samples_clipped_ = 0;
  std::vector<Annotation> annotations_;
  bool closed_ = false;
};

}  // namespace bcisim::eeg
