#include "engine/scenario/document_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "engine/scenario/merge.hpp"
#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario {
namespace {

constexpr const char* kExtendsKey = "extends";

std::filesystem::path identity_of(const std::filesystem::path& file) {
  std::error_code error;
  std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
  return error ? file.lexically_normal() : canonical;
}

// What is at a path that is not a regular file, for "expected a readable scenario file, got ...".
std::string what_is_there(const std::filesystem::path& file) {
  std::error_code error;
  switch (std::filesystem::status(file, error).type()) {
    case std::filesystem::file_type::not_found: return "no such file";
    case std::filesystem::file_type::directory: return "a directory";
    case std::filesystem::file_type::character:
    case std::filesystem::file_type::block: return "a device, not a file";
    case std::filesystem::file_type::fifo: return "a pipe, not a file";
    case std::filesystem::file_type::socket: return "a socket, not a file";
    default: return error ? "a path that cannot be read (" + error.message() + ")" : "no regular file";
  }
}

// Binary data is not YAML: say so, instead of yaml-cpp's message about its first odd byte.
void reject_binary(const std::string& text, const std::string& shown) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string::npos) return;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
  throw ScenarioError(Origin{shown, line, 1}, "", "a scenario file (YAML text)",
                      "binary data (a NUL byte on line " + std::to_string(line) + ")");
}

// yaml-cpp reports a tab in indentation as "illegal map value" or the like; name the tab.
std::string tab_hint(const std::string& text, int error_line) {
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (n < error_line - 1 || n > error_line + 1) continue;
    const std::size_t first = line.find_first_not_of(" \t");
    if (line.find('\t') < first) return " (line " + std::to_string(n) + " is indented with a tab: YAML allows only spaces in indentation)";
  }
  return {};
}

std::string read_text(const std::filesystem::path& file, const std::string& shown) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw ScenarioError(Origin{shown, 0, 0}, "", "a readable scenario file", what_is_there(file));
  }
  std::ifstream stream(file, std::ios::binary);
  if (!stream) {
    throw ScenarioError(Origin{shown, 0, 0}, "", "a readable scenario file",
                        "a file that cannot be opened");
  }
  std::ostringstream text;
  text << stream.rdbuf();
  reject_binary(text.str(), shown);
  return text.str();
}

Tree parse_text(const std::string& text, const std::string& shown) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& error) {
    const Origin origin = error.mark.is_null()
                              ? Origin{shown, 1, 1}
                              : Origin{shown, error.mark.line + 1, error.mark.column + 1};
    throw ScenarioError::with_message(origin, "", "malformed YAML: " + error.msg + tab_hint(text, origin.line));
  }
  if (documents.empty() || documents.front().IsNull()) {
    throw ScenarioError(Origin{shown, 1, 1}, "", "a mapping of scenario keys at the top level",
                        "an empty document");
  }
  if (documents.size() > 1) {
    const Origin origin = tree_from_yaml(documents[1], MarkTranslation{shown}).origin;
    throw ScenarioError(origin, "", "a single YAML document",
                        std::to_string(documents.size()) + " documents");
  }
  Tree tree = tree_from_yaml(documents.front(), MarkTranslation{shown});
  if (tree.kind != Tree::Kind::kMap) {
    throw ScenarioError(tree.origin, "", "a mapping of scenario keys at the top level",
                        describe(tree));
  }
  return tree;
}

Tree load_chain(const std::filesystem::path& file, const std::string& shown,
                std::vector<std::filesystem::path>& chain) {
  Tree tree = parse_text(read_text(file, shown), shown);
  const MapEntry* extends = tree.find(kExtendsKey);
  if (extends == nullptr) return tree;

  const Tree& target = extends->value;
  if (target.kind != Tree::Kind::kScalar) {
    throw ScenarioError(target.origin, kExtendsKey, "the path of a scenario file to extend",
                        describe(target));
  }
  // Relative to the including file, so a scenario folder can be moved as a whole.
  const std::filesystem::path base_file = (file.parent_path() / target.scalar).lexically_normal();
  const std::filesystem::path base_shown =
      (std::filesystem::path(shown).parent_path() / target.scalar).lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(base_file, error)) {
    throw ScenarioError(target.origin, kExtendsKey,
                        "an existing scenario file (relative to this file)",
                        "\"" + target.scalar + "\" (" + base_shown.generic_string() +
                            ": no such file)");
  }
  const std::filesystem::path identity = identity_of(base_file);
  for (const std::filesystem::path& seen : chain) {
    if (seen == identity) {
      throw ScenarioError::with_message(
          target.origin, kExtendsKey,
          "extends cycle: \"" + target.scalar + "\" is already being loaded");
    }
  }
  chain.push_back(identity);
  Tree base = load_chain(base_file, base_shown.generic_string(), chain);
  chain.pop_back();

  tree.erase(kExtendsKey);
  return deep_merge(std::move(base), tree);
}

}  // namespace

Tree load_document(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> chain{identity_of(file)};
  return load_chain(file, file.generic_string(), chain);
}

}  // namespace bcisim::scenario
