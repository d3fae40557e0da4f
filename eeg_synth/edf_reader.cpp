#include "eeg_synth/edf_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace bcisim::eeg {

namespace {

class FieldCursor {
 public:
  FieldCursor(const std::string& bytes, const std::filesystem::path& path)
      : bytes_(bytes), path_(path) {}

  std::string text(std::size_t width, const char* what) {
    if (pos_ + width > bytes_.size()) fail(what, "file too short");
    std::string s = bytes_.substr(pos_, width);
    pos_ += width;
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
  }
  double number(std::size_t width, const char* what) {
    const std::string s = text(width, what);
    std::size_t b = 0;
    while (b < s.size() && s[b] == ' ') ++b;
    const char* first = s.data() + b;
    if (b < s.size() && s[b] == '+') ++first;  // from_chars does not accept a leading '+'
    double v = 0.0;
    const auto res = std::from_chars(first, s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size()) fail(what, "'" + s + "' is not a number");
    // from_chars also reads "inf" and "nan", which no EDF field may hold (EDF 1992: ASCII decimals).
    if (!std::isfinite(v)) fail(what, "'" + s + "' is not a finite number");
    return v;
  }
  std::int64_t integer(std::size_t width, const char* what) {
    const double v = number(width, what);
    // An 8-character field holds at most 99999999; checked before the cast, which is undefined
    // behaviour for a double beyond the integer's range.
    if (std::fabs(v) > 1e15 || v != std::floor(v)) fail(what, "not an integer");
    return static_cast<std::int64_t>(v);
  }
  [[noreturn]] void fail(const char* what, const std::string& why) const {
    throw std::runtime_error("read_edf: " + path_.string() + ": " + what + ": " + why);
  }

 private:
  const std::string& bytes_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
};

double tal_number(const std::string& s, const std::filesystem::path& path) {
  // EDF+ 2.2.2: a sign is mandatory for the onset, absent for the duration.
  std::size_t b = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  double v = 0.0;
  const auto res = std::from_chars(s.data() + b, s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || s.size() == b || !std::isfinite(v))
    throw std::runtime_error("read_edf: " + path.string() + ": bad TAL time '" + s + "'");
  return (b == 1 && s[0] == '-') ? -v : v;
}

// Parses the TALs of one record's annotation bytes (EDF+ 2.2.2, 2.2.3): each TAL is
// onset [0x15 duration] 0x14 (text 0x14)* 0x00; unused trailing bytes are 0x00.
void parse_tals(const std::string& bytes, std::int64_t record, bool first_signal,
                EdfRecording& rec, const std::filesystem::path& path) {
  std::size_t i = 0;
  bool first_tal = true;
  while (i < bytes.size()) {
    if (bytes[i] == '\0') { ++i; continue; }
    const std::size_t end = bytes.find('\0', i);
    if (end == std::string::npos)
      throw std::runtime_error("read_edf: " + path.string() + ": unterminated TAL in record " +
                               std::to_string(record));
    const std::string tal = bytes.substr(i, end - i);
    i = end + 1;
    const std::size_t t0 = tal.find('\x14');
    if (t0 == std::string::npos)
      throw std::runtime_error("read_edf: " + path.string() + ": TAL without 0x14");
    const std::string times = tal.substr(0, t0);
    const std::size_t d = times.find('\x15');
    const double onset = tal_number(times.substr(0, d), path);
    const double duration = d == std::string::npos ? 0.0 : tal_number(times.substr(d + 1), path);
    // Texts between successive 0x14 bytes; the TAL ends with 0x14.
    std::size_t p = t0 + 1;
    bool first_text = true;
    while (p < tal.size()) {
      const std::size_t q = tal.find('\x14', p);
      const std::string text = tal.substr(p, (q == std::string::npos ? tal.size() : q) - p);
      if (first_tal && first_text && first_signal && text.empty()) {
        rec.record_onsets_s.push_back(onset);  // EDF+ 2.2.4: the time-keeping TAL
      } else if (!text.empty()) {
        rec.annotations.push_back({onset, duration, text, record});
      }
      first_text = false;
      if (q == std::string::npos) break;
      p = q + 1;
    }
    first_tal = false;
  }
}

}  // namespace

EdfRecording read_edf(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("read_edf: cannot open " + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  FieldCursor f(bytes, path);
  EdfRecording rec;
  rec.version = f.text(8, "version");
  rec.patient_id = f.text(80, "patient identification");
  rec.recording_id = f.text(80, "recording identification");
  rec.start_date = f.text(8, "start date");
  rec.start_time = f.text(8, "start time");
  rec.header_bytes = f.integer(8, "header bytes");
  rec.reserved = f.text(44, "reserved");
  rec.record_count = f.integer(8, "number of data records");
  rec.record_duration_s = f.number(8, "record duration");
  const std::int64_t ns = f.integer(4, "number of signals");
  if (ns < 1 || rec.header_bytes != 256 * (ns + 1)) f.fail("header bytes", "inconsistent with ns");
  if (rec.reserved.rfind("EDF+D", 0) == 0) f.fail("reserved", "EDF+D is not supported");
  rec.signals.resize(static_cast<std::size_t>(ns));
  for (auto& s : rec.signals) s.label = f.text(16, "label");
  for (auto& s : rec.signals) s.transducer = f.text(80, "transducer");
  for (auto& s : rec.signals) s.physical_dimension = f.text(8, "physical dimension");
  for (auto& s : rec.signals) s.physical_min = f.number(8, "physical minimum");
  for (auto& s : rec.signals) s.physical_max = f.number(8, "physical maximum");
  for (auto& s : rec.signals) s.digital_min = static_cast<int>(f.integer(8, "digital minimum"));
  for (auto& s : rec.signals) s.digital_max = static_cast<int>(f.integer(8, "digital maximum"));
  for (auto& s : rec.signals) s.prefiltering = f.text(80, "prefiltering");
  for (auto& s : rec.signals) s.samples_per_record = f.integer(8, "samples per record");
  for (std::size_t i = 0; i < rec.signals.size(); ++i) f.text(32, "reserved");

  std::int64_t record_bytes = 0;
  std::int64_t spr = -1;
  for (std::size_t i = 0; i < rec.signals.size(); ++i) {
    const auto& s = rec.signals[i];
    if (s.samples_per_record < 1) f.fail("samples per record", "must be >= 1");
    record_bytes += 2 * s.samples_per_record;
    if (s.label == "EDF Annotations") continue;
    if (s.digital_max <= s.digital_min || s.physical_max == s.physical_min)
      f.fail("digital/physical range", "empty for signal " + s.label);
    if (spr >= 0 && s.samples_per_record != spr)
      f.fail("samples per record", "ordinary signals with different rates are not supported");
    spr = s.samples_per_record;
    rec.ordinary_signals.push_back(static_cast<int>(i));
  }
  if (rec.record_count < 0) f.fail("number of data records", "-1 (file not closed by its writer)");
  // Compared by division: the product of two header fields can exceed 64 bits, and nothing may
  // be allocated for records the file does not hold.
  const auto data_bytes = static_cast<std::int64_t>(bytes.size()) - rec.header_bytes;
  if (data_bytes < 0 || (rec.record_count > 0 && rec.record_count > data_bytes / record_bytes))
    f.fail("data records", "file shorter than the header announces");
  if (rec.record_duration_s < 0) f.fail("record duration", "negative");
  if (spr > 0 && rec.record_duration_s > 0) rec.fs_hz = static_cast<double>(spr) / rec.record_duration_s;
  if (!std::isfinite(rec.fs_hz)) f.fail("record duration", "too short for a finite sampling rate");

  const auto channels = static_cast<Eigen::Index>(rec.ordinary_signals.size());
  const Eigen::Index samples = spr > 0 ? static_cast<Eigen::Index>(spr * rec.record_count) : 0;
  rec.digital.resize(channels, samples);
  rec.data.resize(channels, samples);
  std::size_t pos = static_cast<std::size_t>(rec.header_bytes);
  for (std::int64_t r = 0; r < rec.record_count; ++r) {
    Eigen::Index row = 0;
    bool first_annotation_signal = true;
    for (const auto& s : rec.signals) {
      const std::size_t n = static_cast<std::size_t>(s.samples_per_record) * 2;
      if (s.label == "EDF Annotations") {
        parse_tals(bytes.substr(pos, n), r, first_annotation_signal, rec, path);
        first_annotation_signal = false;
      } else {
        for (std::int64_t k = 0; k < s.samples_per_record; ++k) {
          const auto lo = static_cast<unsigned char>(bytes[pos + 2 * k]);
          const auto hi = static_cast<unsigned char>(bytes[pos + 2 * k + 1]);
          rec.digital(row, static_cast<Eigen::Index>(r * spr + k)) =
              static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
        }
        ++row;
      }
      pos += n;
    }
  }
  // EDF 1992 linear scaling from digital to physical values.
  for (Eigen::Index c = 0; c < channels; ++c) {
    const auto& s = rec.signals[static_cast<std::size_t>(rec.ordinary_signals[c])];
    const double gain = (s.physical_max - s.physical_min) / (s.digital_max - s.digital_min);
    for (Eigen::Index j = 0; j < samples; ++j)
      rec.data(c, j) = (rec.digital(c, j) - s.digital_min) * gain + s.physical_min;
  }
  return rec;
}

}  // namespace bcisim::eeg
