#include "engine/run/output_directory.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace bcisim::run {
namespace fs = std::filesystem;

namespace {

fs::path trimmed(fs::path dir) {
  if (!dir.has_filename()) dir = dir.parent_path();  // "out/" -> "out"
  return dir;
}

// The files a run writes at the top of its directory (run_scenario.cpp and the experiments'
// extra files); synth adds one s<NN>/ folder per subject holding eeg.edf.
bool is_run_file(const std::string& name) {
  static const char* const kNames[] = {"scenario.resolved.yaml", "metrics.json", "events.jsonl", "trials.csv",
                                       "trace.csv", "root_locus.csv", "root_locus.features.json"};
  for (const char* n : kNames)
    if (name == n) return true;
  return false;
}

bool is_subject_folder(const fs::directory_entry& e) {
  const std::string name = e.path().filename().string();
  if (!e.is_directory() || name.size() < 3 || name[0] != 's' || name.find_first_not_of("0123456789", 1) != std::string::npos) return false;
  for (const fs::directory_entry& f : fs::directory_iterator(e.path()))
    if (f.path().filename() != "eeg.edf") return false;
  return true;
}

}  // namespace

fs::path staging_dir_of(fs::path final_dir) {
  fs::path p = trimmed(std::move(final_dir));
  p += ".partial";
  return p;
}

OutputTargetCheck inspect_output_target(const fs::path& dir_given) {
  const fs::path dir = trimmed(dir_given);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec || st.type() == fs::file_type::not_found) return {OutputTarget::kAbsent, {}};
  if (st.type() != fs::file_type::directory) {
    return {OutputTarget::kOther, st.type() == fs::file_type::regular ? "is a regular file" : "is not a directory"};
  }
  bool has_run_marker = false, empty = true;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    empty = false;
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && is_run_file(name)) {
      has_run_marker = has_run_marker || name == "scenario.resolved.yaml" || name == "metrics.json";
      continue;
    }
    if (is_subject_folder(e)) continue;
    return {OutputTarget::kOther, "holds " + name + ", which no bcisim run writes"};
  }
  if (ec) return {OutputTarget::kOther, "cannot be read: " + ec.message()};
  if (empty) return {OutputTarget::kEmptyDirectory, {}};
  if (!has_run_marker) return {OutputTarget::kOther, "holds no scenario.resolved.yaml or metrics.json, so it is no bcisim run"};
  return {OutputTarget::kEarlierRun, {}};
}

OutputTargetCheck inspect_output_target(const fs::path& dir_given, std::span<const std::string_view> entries, std::string_view command) {
  const fs::path dir = trimmed(dir_given);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (ec || st.type() == fs::file_type::not_found) return {OutputTarget::kAbsent, {}};
  if (st.type() != fs::file_type::directory) {
    return {OutputTarget::kOther, st.type() == fs::file_type::regular ? "is a regular file" : "is not a directory"};
  }
  bool empty = true;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    empty = false;
    std::string name = e.path().filename().string();
    if (name.ends_with(".tmp")) name.resize(name.size() - 4);
    bool known = false;
    for (std::string_view entry : entries) known = known || name == entry;
    if (!known) return {OutputTarget::kOther, "holds " + e.path().filename().string() + ", which no bcisim " + std::string(command) + " writes"};
  }
  if (ec) return {OutputTarget::kOther, "cannot be read: " + ec.message()};
  return {empty ? OutputTarget::kEmptyDirectory : OutputTarget::kEarlierRun, {}};
}

OutputDirectory::OutputDirectory(fs::path final_dir) : final_dir_(std::move(final_dir)) {
  if (final_dir_.empty()) throw std::runtime_error("output directory name is empty");
  final_dir_ = trimmed(final_dir_);
  staging_dir_ = staging_dir_of(final_dir_);
  std::error_code ec;
  fs::remove_all(staging_dir_, ec);
  fs::create_directories(staging_dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + staging_dir_.string() + ": " + ec.message());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_dir_, ec);  // best effort; never throw from a destructor
  }
}

fs::path OutputDirectory::staging_path(std::string_view name) const {
  const fs::path path = staging_dir_ / fs::path(name);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);  // names may have folders ("s00/eeg.edf")
  if (ec) throw std::runtime_error("cannot create " + path.parent_path().string() + ": " + ec.message());
  return path;
}

void OutputDirectory::write_file(std::string_view name, std::string_view contents) {
  const fs::path path = staging_path(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void OutputDirectory::commit() {
  std::error_code ec;
  if (fs::exists(final_dir_, ec)) {
    fs::remove_all(final_dir_, ec);
    if (ec) throw std::runtime_error("cannot replace " + final_dir_.string() + ": " + ec.message());
  }
  fs::rename(staging_dir_, final_dir_, ec);
  if (ec) throw std::runtime_error("cannot rename " + staging_dir_.string() + " to " + final_dir_.string() + ": " + ec.message());
  committed_ = true;
}

}  // namespace bcisim::run
