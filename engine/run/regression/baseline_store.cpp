#include "engine/run/regression/baseline_store.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "engine/run/regression/comparison.hpp"

namespace bcisim::run::regression {
namespace fs = std::filesystem;

namespace {

fs::path sibling(const fs::path& dir, const char* suffix) {
  fs::path p = dir;
  if (!p.has_filename()) p = p.parent_path();
  p += suffix;
  return p;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

constexpr const char* kChangesHeader =
    "# Baseline changes\n\n"
    "One line per `bcisim regress --update`: the date (UTC), why the figures moved (`--reason`), and\n"
    "what moved against the previous baseline.\n\n";

}  // namespace

std::string recover_interrupted_update(const fs::path& baselines_dir) {
  std::string done;
  std::error_code ec;
  const fs::path staging = sibling(baselines_dir, ".partial");
  const fs::path old = sibling(baselines_dir, ".old");
  if (!fs::exists(baselines_dir, ec) && fs::is_directory(old, ec)) {
    fs::rename(old, baselines_dir, ec);
    if (ec) throw std::runtime_error("cannot restore " + old.string() + ": " + ec.message());
    done += "restored " + baselines_dir.string() + " from " + old.string() + " (an update was interrupted; it did not happen)\n";
  }
  if (fs::exists(staging, ec)) {
    fs::remove_all(staging, ec);
    if (ec) throw std::runtime_error("cannot remove " + staging.string() + ": " + ec.message());
    done += "removed " + staging.string() + ", left by an interrupted update\n";
  }
  if (fs::exists(old, ec)) {
    fs::remove_all(old, ec);
    done += "removed " + old.string() + ", left by an interrupted update\n";
  }
  return done;
}

std::vector<std::string> baseline_names(const fs::path& baselines_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(baselines_dir, ec)) return names;
  for (const fs::directory_entry& e : fs::directory_iterator(baselines_dir))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void update_baselines(const fs::path& baselines_dir, const std::vector<BaselineUpdate>& updates, const std::vector<std::string>& retired,
                      const std::string& changes_line) {
  const fs::path staging = sibling(baselines_dir, ".partial");
  std::error_code ec;
  fs::remove_all(staging, ec);
  const bool had_baselines = fs::is_directory(baselines_dir);
  if (had_baselines) {
    fs::copy(baselines_dir, staging, fs::copy_options::recursive, ec);
    if (ec) throw std::runtime_error("cannot copy " + baselines_dir.string() + " to " + staging.string() + ": " + ec.message());
  } else {
    fs::create_directories(staging, ec);
    if (ec) throw std::runtime_error("cannot create " + staging.string() + ": " + ec.message());
  }
  try {
    for (const std::string& name : retired) fs::remove_all(staging / name);
    for (const BaselineUpdate& u : updates) {
      const fs::path dir = staging / u.scenario;
      fs::remove_all(dir);
      fs::create_directories(dir);
      copy_into(u.run_dir / "metrics.json", dir / "metrics.json");
      copy_into(u.run_dir / "trials.csv", dir / "trials.csv");
      write_file(dir / "files.sha256", format_digests(digest_run_files(u.run_dir)));
    }
    const fs::path changes = staging / "CHANGES.md";
    std::string text;
    if (fs::exists(changes)) {
      std::ifstream in(changes, std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      if (!text.empty() && text.back() != '\n') text += '\n';
    } else {
      text = kChangesHeader;
    }
    write_file(changes, text + changes_line + "\n");
  } catch (const std::exception&) {
    fs::remove_all(staging, ec);
    throw;
  }

  if (!had_baselines) {
    fs::create_directories(baselines_dir.parent_path().empty() ? fs::path(".") : baselines_dir.parent_path());
    fs::rename(staging, baselines_dir);
    return;
  }
  // One atomic exchange of the two trees; afterwards `staging` holds the old one.
  if (renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, baselines_dir.c_str(), RENAME_EXCHANGE) != 0) {
    const int err = errno;
    if (err != EINVAL && err != ENOSYS) {
      fs::remove_all(staging, ec);
      throw std::runtime_error("cannot exchange " + staging.string() + " and " + baselines_dir.string() + ": " + std::strerror(err));
    }
    // A file system without RENAME_EXCHANGE: two renames; recover_interrupted_update() mends a
    // kill between them.
    const fs::path old = sibling(baselines_dir, ".old");
    fs::remove_all(old, ec);
    fs::rename(baselines_dir, old);
    fs::rename(staging, baselines_dir);
    fs::remove_all(old, ec);
    return;
  }
  fs::remove_all(staging, ec);
}

}  // namespace bcisim::run::regression
