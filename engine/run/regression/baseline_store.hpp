#pragma once
// results/baselines/ on disk: what `bcisim regress --update` writes and how.
//
//   results/baselines/<scenario>/metrics.json   the run's metrics.json, byte for byte
//   results/baselines/<scenario>/trials.csv     its trials.csv (the per-movement or per-subject
//                                               values behind the means: significance tests)
//   results/baselines/<scenario>/files.sha256   the SHA-256 of every other output file
//                                               (`sha256sum -c` format)
//   results/baselines/tolerances.yaml           comparison rules (tolerances.hpp)
//   results/baselines/CHANGES.md                one line per update: date, reason, what moved
//
// An update never leaves a half-written baseline: the new tree is assembled in
// "<baselines>.partial" (a copy of the old one with the updated scenarios replaced and the
// CHANGES.md line appended) and exchanged with the old tree in one atomic renameat2
// (RENAME_EXCHANGE); the old tree is then removed. A process killed at any point leaves the old
// tree or the new one in place, and at most a leftover "<baselines>.partial" that the next
// regress removes.
#include <filesystem>
#include <string>
#include <vector>

namespace bcisim::run::regression {

// Cleans up after an update that was killed: removes "<baselines>.partial"; if the baselines
// folder itself is missing while "<baselines>.old" exists (the non-atomic fallback was cut
// between its two renames), puts the old tree back. Returns what it did (empty: nothing).
std::string recover_interrupted_update(const std::filesystem::path& baselines_dir);

struct BaselineUpdate {
  std::string scenario;
  std::filesystem::path run_dir;  // a complete run directory
};

// Writes the baselines (throws std::runtime_error when it cannot; then nothing has changed).
// `retired` names baseline folders to remove (scenarios no longer in the suite).
void update_baselines(const std::filesystem::path& baselines_dir, const std::vector<BaselineUpdate>& updates,
                      const std::vector<std::string>& retired, const std::string& changes_line);

// The baseline folders present (names of sub-folders), sorted.
std::vector<std::string> baseline_names(const std::filesystem::path& baselines_dir);

}  // namespace bcisim::run::regression
