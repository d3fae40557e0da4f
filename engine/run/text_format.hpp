#pragma once
// printf-style formatting of one number for the human-readable summaries and tables that runs
// and the CLI print (never for result files: those use shortest round-trip JSON/CSV numbers).
#include <cstdio>
#include <string>

namespace bcisim::run {

inline std::string format_double(const char* printf_format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

}  // namespace bcisim::run
