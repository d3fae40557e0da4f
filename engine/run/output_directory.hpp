#pragma once
// A run's output directory, written so that an interrupted run never leaves output that looks
// complete (DESIGN.md, "Programs and files"): every file goes into a sibling staging directory
// "<dir>.partial", and only commit() renames it to <dir>. A run that fails or is killed leaves
// at most "<dir>.partial", never <dir> with some files missing.
#include <filesystem>
#include <string>
#include <string_view>

namespace bcisim::run {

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
