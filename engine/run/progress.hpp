#pragma once
// Progress of long work (DESIGN.md, "Programs and files": long work shows progress on a
// terminal and stays quiet in CI). Experiments report "what, done, total"; the CLI decides
// whether and where to show it. Progress never reaches the results.
#include <cstdint>
#include <functional>
#include <string_view>

namespace bcisim::run {

using Progress = std::function<void(std::string_view what, std::int64_t done, std::int64_t total)>;

inline void report(const Progress& progress, std::string_view what, std::int64_t done, std::int64_t total) {
  if (progress) progress(what, done, total);
}

}  // namespace bcisim::run
