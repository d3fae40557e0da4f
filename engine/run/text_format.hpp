#pragma once
// printf-style formatting of one number for the human-readable summaries and tables that runs
// and the CLI print (never for result files: those use shortest round-trip JSON/CSV numbers).
#include <cstddef>
#include <cstdio>
#include <string>

namespace bcisim::run {

// "1 subject", "3 subjects".
inline std::string count_of(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

inline std::string format_double(const char* printf_format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

}  // namespace bcisim::run
