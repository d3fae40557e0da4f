#pragma once
// A run's output directory, written so that an interrupted run never leaves output that looks
// complete (DESIGN.md, "Programs and files"): every file goes into a sibling staging directory
// "<dir>.partial", and only commit() renames it to <dir>. A run that fails or is killed leaves
// at most "<dir>.partial", never <dir> with some files missing.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace bcisim::run {

// What is at the path a run is about to write. A mistyped --out must never destroy data: a run
// replaces only an earlier run (a directory holding nothing but the files runs write), and
// anything else is refused unless the user forces it.
enum class OutputTarget {
  kAbsent,          // nothing there
  kEmptyDirectory,  // an empty directory
  kEarlierRun,      // a directory holding scenario.resolved.yaml or metrics.json and only run files
  kOther,           // a file, or a directory with anything else in it: `reason` says what
};
struct OutputTargetCheck {
  OutputTarget kind = OutputTarget::kAbsent;
  std::string reason;  // kOther: "is a regular file", "holds notes.txt, which no bcisim run writes"
};
OutputTargetCheck inspect_output_target(const std::filesystem::path& dir);
// The same for a command that writes a directory of its own layout (bcisim sweep: points/,
// logs/, sweep.csv, sweep.json): kEarlierRun when every entry is one of `entries` (and a
// temporary "<entry>.tmp" of an interrupted write).
OutputTargetCheck inspect_output_target(const std::filesystem::path& dir, std::span<const std::string_view> entries,
                                        std::string_view command);

// The staging directory of a run into `final_dir`: "<final_dir>.partial".
std::filesystem::path staging_dir_of(std::filesystem::path final_dir);

class OutputDirectory {
 public:
  // Creates (or empties) the staging directory. Throws std::runtime_error if it cannot.
  explicit OutputDirectory(std::filesystem::path final_dir);
  ~OutputDirectory();  // removes the staging directory unless committed
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  // Writes a whole file (binary, exact bytes) into the staging directory.
  void write_file(std::string_view name, std::string_view contents);
  // Path of a file in the staging directory, for writers that stream (e.g. EDF).
  std::filesystem::path staging_path(std::string_view name) const;

  // Replaces <dir> (if present) by the staging directory. After this the destructor keeps it.
  void commit();
  const std::filesystem::path& final_dir() const { return final_dir_; }

 private:
  std::filesystem::path final_dir_;
  std::filesystem::path staging_dir_;
  bool committed_ = false;
};

}  // namespace bcisim::run
