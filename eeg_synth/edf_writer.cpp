#include "eeg_synth/edf_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace bcisim::eeg {

namespace {

// EDF 1992: samples are 2-byte two's complement integers; we use the full range so that the
// quantisation step is the smallest the format allows.
constexpr int kDigitalMin = -32768;
constexpr int kDigitalMax = 32767;
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
constexpr std::array<const char*, 12> kMonths = {"JAN", "FEB", "MAR", "APR", "MAY", "JUN",
                                                 "JUL", "AUG", "SEP", "OCT", "NOV", "DEC"};

// Header fields are left-justified printable US-ASCII (bytes 32..126) padded with spaces
// (EDF 1992; EDF+ 2.1.1).
void put_field(std::string& out, const std::string& text, std::size_t width, const char* what) {
  if (text.size() > width)
    throw std::invalid_argument("EdfWriter: " + std::string(what) + " '" + text + "' is longer than " +
                                std::to_string(width) + " characters");
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
      throw std::invalid_argument("EdfWriter: " + std::string(what) + " '" + text +
                                  "' contains a character outside printable US-ASCII");
  out += text;
  out.append(width - text.size(), ' ');
}

// EDF+ 2.1.3: identification subfields are separated by single spaces, so a subfield must not
// contain one; the spec asks to replace spaces by '_'. An empty subfield is written "X".
std::string subfield(std::string s) {
  if (s.empty()) return "X";
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

std::string two_digits(int v) {
  std::string s = std::to_string(v);
  return s.size() < 2 ? "0" + s : s;
}

// A number in an 8-character header field. The shortest round-trip text is used when it fits
// (e.g. "-3200", "0.5"); otherwise the most fraction digits that fit. Readers scale with the
// text, so the caller parses the result back and uses that value.
std::string fit_number(double v, const char* what) {
  std::array<char, 64> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
  std::string s(buf.data(), res.ptr);
  if (s.size() <= 8) return s;
  for (int precision = 7; precision >= 0; --precision) {
    res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, precision);
    s.assign(buf.data(), res.ptr);
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    if (s.size() <= 8) return s;
  }
  throw std::invalid_argument("EdfWriter: " + std::string(what) + " " + std::to_string(v) +
                              " does not fit an 8-character EDF field");
}

double parse_number(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

// Seconds from an exact count of nanoseconds, as EDF+ 2.2.2 wants them: digits and an optional
// '.' with the fraction, no exponent. Written from the integer, so the text is exact.
std::string seconds_text(std::int64_t ns) {
  std::string s = std::to_string(ns / kNsPerSecond);
  std::int64_t frac = ns % kNsPerSecond;
  if (frac != 0) {
    std::string f = std::to_string(frac);
    f.insert(0, 9 - f.size(), '0');
    while (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return s;
}

std::int64_t to_ns_checked(double seconds, const char* what) {
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > 9.0e9)
    throw std::invalid_argument("EdfWriter::add_annotation: " + std::string(what) +
                                " must be finite and >= 0 seconds");
  return kernel::Time::from_seconds_rounded(seconds).ns();
}

}  // namespace

EdfWriter::EdfWriter(std::filesystem::path path, std::vector<std::string> channel_labels,
                     double fs_hz, EdfOptions options)
    : path_(std::move(path)), labels_(std::move(channel_labels)), fs_hz_(fs_hz),
      options_(std::move(options)) {
  if (labels_.empty()) throw std::invalid_argument("EdfWriter: no channels");
  for (auto& l : labels_) {
    l = options_.label_prefix + l;
    if (l.empty() || l.size() > 16)
      throw std::invalid_argument("EdfWriter: channel label '" + l +
                                  "' must have 1 to 16 characters (EDF 1992)");
    if (l == "EDF Annotations")
      throw std::invalid_argument("EdfWriter: 'EDF Annotations' is reserved (EDF+ 2.2.1)");
  }
  for (std::size_t i = 0; i < labels_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (labels_[i] == labels_[j])
        throw std::invalid_argument("EdfWriter: duplicate channel label '" + labels_[i] + "'");
  if (!(fs_hz_ > 0.0) || !std::isfinite(fs_hz_))
    throw std::invalid_argument("EdfWriter: fs_hz must be finite and > 0");

  // Record duration: its header text is what readers use, so derive everything from the text.
  if (!(options_.record_duration_s > 0.0))
    throw std::invalid_argument("EdfWriter: record_duration_s must be > 0");
  record_duration_text_ = fit_number(options_.record_duration_s, "record duration");
  const double duration_s = parse_number(record_duration_text_);
  const double spr = fs_hz_ * duration_s;
  samples_per_record_ = std::llround(spr);
  if (samples_per_record_ < 1 || std::abs(spr - static_cast<double>(samples_per_record_)) > 1e-9 * spr)
    throw std::invalid_argument("EdfWriter: fs_hz * record_duration_s = " + std::to_string(spr) +
                                " is not a whole number of samples per data record");
  record_duration_ns_ = std::llround(duration_s * 1e9);

  physical_min_text_ = fit_number(options_.physical_min_uv, "physical minimum");
  physical_max_text_ = fit_number(options_.physical_max_uv, "physical maximum");
  physical_min_uv_ = parse_number(physical_min_text_);
  physical_max_uv_ = parse_number(physical_max_text_);
  if (!(physical_min_uv_ < physical_max_uv_))
    throw std::invalid_argument("EdfWriter: physical minimum must be below the maximum");

  const auto& st = options_.start;
  if (st.year < 1985 || st.year > 2084 || st.month < 1 || st.month > 12 || st.day < 1 ||
      st.day > 31 || st.hour < 0 || st.hour > 23 || st.minute < 0 || st.minute > 59 ||
      st.second < 0 || st.second > 59)
    throw std::invalid_argument(
        "EdfWriter: start date/time out of range (EDF's two-digit year covers 1985-2084)");

  record_bytes_.assign(
      static_cast<std::size_t>(samples_per_record_) * labels_.size() * 2, '\0');
  samples_path_ = path_;
  samples_path_ += ".samples.part";
  part_path_ = path_;
  part_path_ += ".part";
  samples_.open(samples_path_, std::ios::binary | std::ios::trunc);
  if (!samples_)
    throw std::runtime_error("EdfWriter: cannot create " + samples_path_.string() + ": " +
                             std::strerror(errno));
}

EdfWriter::~EdfWriter() {
  if (!closed_) discard_temporaries();
}

void EdfWriter::discard_temporaries() noexcept {
  samples_.close();
  std::error_code ec;
  std::filesystem::remove(samples_path_, ec);
  std::filesystem::remove(part_path_, ec);
}

double EdfWriter::step_uv() const {
  return (physical_max_uv_ - physical_min_uv_) / (kDigitalMax - kDigitalMin);
}

void EdfWriter::append(const Eigen::Ref<const Eigen::MatrixXd>& block) {
  if (closed_) throw std::logic_error("EdfWriter::append: writer is closed");
  const auto channels = static_cast<Eigen::Index>(labels_.size());
  if (block.rows() != channels)
    throw std::invalid_argument("EdfWriter::append: block has " + std::to_string(block.rows()) +
                                " rows, the recording has " + std::to_string(channels) +
                                " channels");
  // EDF 1992: physical = (digital - dmin) * (pmax - pmin) / (dmax - dmin) + pmin; invert it and
  // round to the nearest digital value, so the error is at most half a step.
  // Checked before anything is written, so that a rejected block leaves the writer unchanged.
  if (block.hasNaN()) throw std::invalid_argument("EdfWriter::append: block contains NaN");
  const double pmin = physical_min_uv_;
  const double pmax = physical_max_uv_;
  const double scale = (kDigitalMax - kDigitalMin) / (pmax - pmin);
  for (Eigen::Index j = 0; j < block.cols(); ++j) {
    for (Eigen::Index c = 0; c < channels; ++c) {
      const double x = block(c, j);
      long d;
      if (x < pmin) {
        d = kDigitalMin;
        ++samples_clipped_;
      } else if (x > pmax) {
        d = kDigitalMax;
        ++samples_clipped_;
      } else {
        d = std::clamp<long>(std::lround((x - pmin) * scale + kDigitalMin), kDigitalMin, kDigitalMax);
      }
      // EDF 1992: little-endian two's complement.
      const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(d));
      const std::size_t at = static_cast<std::size_t>(c * samples_per_record_ + fill_) * 2;
      record_bytes_[at] = static_cast<char>(u & 0xFF);
      record_bytes_[at + 1] = static_cast<char>(u >> 8);
    }
    ++samples_appended_;
    if (++fill_ == samples_per_record_) flush_record();
  }
}

void EdfWriter::flush_record() {
  samples_.write(record_bytes_.data(), static_cast<std::streamsize>(record_bytes_.size()));
  if (!samples_)
    throw std::runtime_error("EdfWriter: write to " + samples_path_.string() + " failed");
  ++records_flushed_;
  fill_ = 0;
}

void EdfWriter::add_annotation(double onset_s, double duration_s, std::string text) {
  const std::int64_t onset = to_ns_checked(onset_s, "onset");
  const std::int64_t duration = to_ns_checked(duration_s, "duration");
  add_annotation(kernel::Time::from_ns(onset), kernel::Time::from_ns(duration), std::move(text));
}

void EdfWriter::add_annotation(kernel::Time onset, kernel::Time duration, std::string text) {
  if (closed_) throw std::logic_error("EdfWriter::add_annotation: writer is closed");
  if (onset.ns() < 0 || duration.ns() < 0)
    throw std::invalid_argument("EdfWriter::add_annotation: onset and duration must be >= 0");
  for (const char c : text)
    if (c == '\x00' || c == '\x14' || c == '\x15')
      throw std::invalid_argument(
          "EdfWriter::add_annotation: text contains a TAL delimiter (0x00, 0x14 or 0x15)");
  annotations_.push_back(
      {onset.ns(), duration.ns(), std::move(text), static_cast<std::int64_t>(annotations_.size())});
}

// Pads the last record with the digital value nearest to 0 uV: EDF+C has no way to say a record
// is partial, so the padding is a flat, obviously artificial line.
void EdfWriter::pad_last_record() {
  const auto zero = static_cast<std::int16_t>(std::clamp<long>(
      std::lround(-physical_min_uv_ * (kDigitalMax - kDigitalMin) /
                      (physical_max_uv_ - physical_min_uv_) + kDigitalMin),
      kDigitalMin, kDigitalMax));
  const auto u = static_cast<std::uint16_t>(zero);
  for (std::size_t c = 0; c < labels_.size(); ++c)
    for (std::int64_t k = fill_; k < samples_per_record_; ++k) {
      const std::size_t at = (c * static_cast<std::size_t>(samples_per_record_) +
                              static_cast<std::size_t>(k)) * 2;
      record_bytes_[at] = static_cast<char>(u & 0xFF);
      record_bytes_[at + 1] = static_cast<char>(u >> 8);
    }
}

// The TALs of every record (EDF+ 2.2.2-2.2.4) and the bytes of the annotation signal per record.
EdfWriter::RecordAnnotations EdfWriter::record_annotations(std::int64_t n_records) const {
  // The time-keeping TAL first, then the annotations whose onset falls in the record, in onset
  // order (ties: insertion order).
  std::vector<Annotation> sorted = annotations_;
  std::sort(sorted.begin(), sorted.end(), [](const Annotation& a, const Annotation& b) {
    return a.onset_ns != b.onset_ns ? a.onset_ns < b.onset_ns : a.seq < b.seq;
  });
  std::vector<std::string> tals(static_cast<std::size_t>(n_records));
  // Built with append() rather than "literal" + std::string, which trips GCC 12's false
  // -Wrestrict positive (GCC bug 105329).
  auto append_tal = [](std::string& t, std::int64_t onset_ns, std::int64_t duration_ns,
                       const std::string& text) {
    t += '+';
    t += seconds_text(onset_ns);
    if (duration_ns > 0) {
      t += '\x15';
      t += seconds_text(duration_ns);
    }
    t += '\x14';
    t += text;
    t += '\x14';
    t += '\0';
  };
  for (std::int64_t r = 0; r < n_records; ++r)
    append_tal(tals[static_cast<std::size_t>(r)], r * record_duration_ns_, 0, "");
  for (const auto& a : sorted) {
    const std::int64_t r = std::min(a.onset_ns / record_duration_ns_, n_records - 1);
    append_tal(tals[static_cast<std::size_t>(r)], a.onset_ns, a.duration_ns, a.text);
  }
  std::size_t annotation_bytes = 0;
  for (const auto& t : tals) annotation_bytes = std::max(annotation_bytes, t.size());
  annotation_bytes += annotation_bytes % 2;  // whole 2-byte "samples" (EDF+ 2.2.1)
  if (annotation_bytes == 0) annotation_bytes = 2;

  return {std::move(tals), annotation_bytes};
}

// The main header and the signal headers (EDF 1992; EDF+ 2.1.1, 2.1.3).
std::string EdfWriter::header_text(std::int64_t n_records, std::size_t annotation_bytes) const {
  // Main header, 256 bytes.
  const auto& st = options_.start;
  const std::string date_text = two_digits(st.day) + "-" + kMonths[st.month - 1] + "-" +
                                std::to_string(st.year);
  const std::size_t ns = labels_.size() + 1;
  std::string header;
  header.reserve(256 * (ns + 1));
  put_field(header, "0", 8, "version");
  put_field(header,
            subfield(options_.patient_code) + " " + subfield(options_.patient_sex) + " " +
                subfield(options_.patient_birthdate) + " " + subfield(options_.patient_name),
            80, "patient identification");
  put_field(header,
            "Startdate " + date_text + " " + subfield(options_.recording_admin_code) + " " +
                subfield(options_.technician) + " " + subfield(options_.equipment),
            80, "recording identification");
  put_field(header, two_digits(st.day) + "." + two_digits(st.month) + "." +
                        two_digits(st.year % 100), 8, "start date");
  put_field(header, two_digits(st.hour) + "." + two_digits(st.minute) + "." +
                        two_digits(st.second), 8, "start time");
  put_field(header, std::to_string(256 * (ns + 1)), 8, "header bytes");
  put_field(header, "EDF+C", 44, "reserved");
  put_field(header, std::to_string(n_records), 8, "number of data records");
  put_field(header, record_duration_text_, 8, "record duration");
  put_field(header, std::to_string(ns), 4, "number of signals");
  // Signal headers: each field for all signals, then the next field (EDF 1992).
  const std::string annotation_label = "EDF Annotations";
  for (const auto& l : labels_) put_field(header, l, 16, "label");
  put_field(header, annotation_label, 16, "label");
  for (std::size_t i = 0; i < labels_.size(); ++i) put_field(header, options_.transducer, 80, "transducer");
  put_field(header, "", 80, "transducer");
  for (std::size_t i = 0; i < labels_.size(); ++i) put_field(header, "uV", 8, "physical dimension");
  put_field(header, "", 8, "physical dimension");
  // EDF+ 2.2.1: the annotation signal needs distinct physical extremes; -1/1 is the custom.
  for (std::size_t i = 0; i < labels_.size(); ++i) put_field(header, physical_min_text_, 8, "physical minimum");
  put_field(header, "-1", 8, "physical minimum");
  for (std::size_t i = 0; i < labels_.size(); ++i) put_field(header, physical_max_text_, 8, "physical maximum");
  put_field(header, "1", 8, "physical maximum");
  for (std::size_t i = 0; i < ns; ++i) put_field(header, std::to_string(kDigitalMin), 8, "digital minimum");
  for (std::size_t i = 0; i < ns; ++i) put_field(header, std::to_string(kDigitalMax), 8, "digital maximum");
  for (std::size_t i = 0; i < labels_.size(); ++i) put_field(header, options_.prefiltering, 80, "prefiltering");
  put_field(header, "", 80, "prefiltering");
  for (std::size_t i = 0; i < labels_.size(); ++i)
    put_field(header, std::to_string(samples_per_record_), 8, "samples per record");
  put_field(header, std::to_string(annotation_bytes / 2), 8, "samples per record");
  for (std::size_t i = 0; i < ns; ++i) put_field(header, "", 32, "reserved");

  return header;
}

// The final file: the header, then each data record followed by its annotation slot.
void EdfWriter::write_file(const std::string& header, const RecordAnnotations& annotations, std::int64_t n_records) {
  std::ofstream out(part_path_, std::ios::binary | std::ios::trunc);
  if (!out)
    throw std::runtime_error("EdfWriter: cannot create " + part_path_.string() + ": " +
                             std::strerror(errno));
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  std::ifstream in(samples_path_, std::ios::binary);
  if (!in) throw std::runtime_error("EdfWriter: cannot reopen " + samples_path_.string());
  std::string slot;
  for (std::int64_t r = 0; r < n_records; ++r) {
    in.read(record_bytes_.data(), static_cast<std::streamsize>(record_bytes_.size()));
    if (!in) throw std::runtime_error("EdfWriter: short read from " + samples_path_.string());
    out.write(record_bytes_.data(), static_cast<std::streamsize>(record_bytes_.size()));
    slot = annotations.tals[static_cast<std::size_t>(r)];
    slot.resize(annotations.bytes, '\0');  // unused bytes are 0 (EDF+ 2.2.2)
    out.write(slot.data(), static_cast<std::streamsize>(slot.size()));
  }
  in.close();
  out.close();
  if (!out) throw std::runtime_error("EdfWriter: writing " + part_path_.string() + " failed");
}

void EdfWriter::close() {
  if (closed_) return;
  closed_ = true;  // from here on, failure discards the temporaries and leaves no target
  try {
    if (fill_ > 0) {
      pad_last_record();
      flush_record();
    }
    samples_.close();
    if (!samples_)
      throw std::runtime_error("EdfWriter: closing " + samples_path_.string() + " failed");
    const std::int64_t n_records = records_flushed_;
    if (n_records == 0 && !annotations_.empty())
      throw std::logic_error("EdfWriter::close: annotations but no samples; an EDF+ annotation "
                             "must live in a data record");
    const RecordAnnotations annotations = record_annotations(n_records);
    write_file(header_text(n_records, annotations.bytes), annotations, n_records);
    std::filesystem::rename(part_path_, path_);  // throws std::filesystem::filesystem_error
    std::error_code ec;
    std::filesystem::remove(samples_path_, ec);
  } catch (...) {
    discard_temporaries();
    throw;
  }
}

}  // namespace bcisim::eeg
