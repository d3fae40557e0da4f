#pragma once
// Shared pieces of the libFuzzer harnesses (tests/fuzz/README.md).
//
// Each harness checks a contract, not only "no crash": a violation prints what was expected and
// what happened, then aborts, which libFuzzer reports as a crash and saves as crash-<sha1>.
// Every harness works in its own temporary folder (made once per process, also the working
// directory, so that a relative write by the code under test would land there and be seen).
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <string_view>

#include <unistd.h>

namespace bcisim::fuzz {

// Prints the broken contract and aborts (libFuzzer then saves the input).
[[noreturn]] inline void violated(std::string_view contract, std::string_view detail) {
  std::cerr << "fuzz contract violated: " << contract << "\n  " << detail << "\n";
  std::abort();
}

inline void require(bool condition, std::string_view contract, std::string_view detail = {}) {
  if (!condition) violated(contract, detail);
}

// The process's scratch folder: /tmp/bcisim-fuzz-<name>-<pid>, created empty and made the
// working directory. Removed at exit.
inline const std::filesystem::path& scratch_dir(std::string_view harness) {
  static const std::filesystem::path dir = [&] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("bcisim-fuzz-" + std::string(harness) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    std::filesystem::current_path(d);
    static const std::filesystem::path removed_at_exit = d;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(removed_at_exit, ignored);
    });
    return d;
  }();
  return dir;
}

// Writes `bytes` to `file` exactly (binary).
void write_bytes(const std::filesystem::path& file, std::string_view bytes);

// The names of the entries directly in `dir`, sorted.
std::set<std::string> entries_of(const std::filesystem::path& dir);

// The "no output is written" contract: `dir` holds exactly `expected` (the inputs the harness
// put there), nothing more.
void require_nothing_written(const std::filesystem::path& dir, const std::set<std::string>& expected);

// Copies every shipped scenario (scenarios/*.yaml) into `dir`, so that a fuzzed file's
// `extends:` resolves; returns their names.
std::set<std::string> copy_shipped_scenarios(const std::filesystem::path& dir);

// True when `message` starts with "<file>:<line>:<col>: " with line and col positive integers
// and <file> equal to one of `files` (as the loader shows them).
bool starts_with_location(std::string_view message, const std::set<std::string>& files);

}  // namespace bcisim::fuzz
