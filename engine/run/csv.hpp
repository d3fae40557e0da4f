#pragma once
// CSV as the output directories write it (trials.csv, trace.csv, sweep.csv) and as
// `bcisim regress` reads it back: RFC 4180, a header row, "\n" line ends, a field quoted only
// when it holds a comma, a quote or a line break.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace bcisim::run {

// The field as written: as is, or in double quotes with inner quotes doubled.
std::string csv_field(std::string_view text);

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header

  // Index of a header column, or npos.
  std::size_t column(std::string_view name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Parses RFC 4180 text ("\n" or "\r\n" line ends; the last line end optional). Throws
// std::runtime_error naming `where`, the line and what is wrong: no header, an unterminated
// quote, a row whose field count differs from the header's.
CsvTable parse_csv(std::string_view text, const std::string& where);

}  // namespace bcisim::run
