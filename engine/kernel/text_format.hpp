#pragma once
// printf-style text of one number, the one formatter of the tree: summaries and tables that runs
// and the CLI print, failure reasons ("joint 3 reached its upper limit 2.65 rad at t = 29.3 s"),
// and fixed-precision CSV cells (trials.csv writes "%.6g"). Text that must read back to the same
// double (metrics.json, events.jsonl, scenario.resolved.yaml) uses the shortest round-trip form
// instead (json_text.hpp, engine/scenario/number_format.hpp). In the kernel, which depends on
// nothing, so that models (plant, arm) and engine share it.
#include <cstddef>
#include <cstdio>
#include <string>

namespace bcisim::kernel {

inline std::string format_double(const char* printf_format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, value);
  return buf;
}

// "1 subject", "3 subjects".
inline std::string count_of(std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

}  // namespace bcisim::kernel
