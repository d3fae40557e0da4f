#include "engine/run/output_directory.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace bcisim::run {
namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(fs::path final_dir) : final_dir_(std::move(final_dir)) {
  if (final_dir_.empty()) throw std::runtime_error("output directory name is empty");
  fs::path trimmed = final_dir_;
  if (!trimmed.has_filename()) trimmed = trimmed.parent_path();  // "out/" -> "out"
  final_dir_ = trimmed;
  staging_dir_ = final_dir_;
  staging_dir_ += ".partial";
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
