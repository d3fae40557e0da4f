#include "tests/fuzz/fuzz_support.hpp"

#include <cctype>
#include <fstream>

namespace bcisim::fuzz {

void write_bytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  require(static_cast<bool>(out), "the harness can write its input file", file.string());
}

std::set<std::string> entries_of(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}

void require_nothing_written(const std::filesystem::path& dir, const std::set<std::string>& expected) {
  const std::set<std::string> found = entries_of(dir);
  if (found == expected) return;
  std::string extra;
  for (const auto& name : found)
    if (!expected.contains(name)) extra += " " + name;
  violated("a reader writes nothing", "new entries in " + dir.string() + ":" + extra);
}

std::set<std::string> copy_shipped_scenarios(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(BCISIM_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    std::filesystem::copy_file(entry.path(), dir / entry.path().filename(), std::filesystem::copy_options::overwrite_existing);
    names.insert(entry.path().filename().string());
  }
  return names;
}

bool starts_with_location(std::string_view message, const std::set<std::string>& files) {
  for (const auto& file : files) {
    if (!message.starts_with(file) || message.size() <= file.size() || message[file.size()] != ':') continue;
    std::size_t i = file.size() + 1;
    auto positive_number = [&] {
      const std::size_t first = i;
      while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) ++i;
      return i > first && message[first] != '0';
    };
    if (!positive_number() || i >= message.size() || message[i++] != ':') continue;
    if (!positive_number() || message.substr(i, 2) != ": ") continue;
    return true;
  }
  return false;
}

}  // namespace bcisim::fuzz
