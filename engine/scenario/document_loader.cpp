#include "engine/scenario/document_loader.hpp"

#include <yaml-cpp/eventhandler.h>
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

// Counts the documents of a YAML stream and keeps where the second one's first node is. Not
// YAML::LoadAll: in yaml-cpp 0.7 (Debian's) it loops forever on some malformed streams, adding a
// null document per turn until memory runs out (jbeder/yaml-cpp#1319, fixed in 0.8; found by
// tests/fuzz/fuzz_scenario_loader). The counting here stops at kMaxDocuments.
class DocumentCounter final : public YAML::EventHandler {
 public:
  static constexpr int kMaxDocuments = 100;
  int documents = 0;
  YAML::Mark second_document_node = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark&) override { ++documents; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override { node(mark); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override { node(mark); }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (documents == 2 && second_document_node.is_null()) second_document_node = mark;
  }
};

Tree parse_text(const std::string& text, const std::string& shown) {
  YAML::Node document;
  int documents = 0;
  YAML::Mark second_document = YAML::Mark::null_mark();
  try {
    document = YAML::Load(text);  // the first document only
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    while (documents < DocumentCounter::kMaxDocuments && parser.HandleNextDocument(counter)) ++documents;
    second_document = counter.second_document_node;
  } catch (const YAML::Exception& error) {
    const Origin origin = error.mark.is_null()
                              ? Origin{shown, 1, 1}
                              : Origin{shown, error.mark.line + 1, error.mark.column + 1};
    throw ScenarioError::with_message(origin, "", "malformed YAML: " + printable(error.msg) + tab_hint(text, origin.line));
  }
  if (documents == 0 || document.IsNull()) {
    throw ScenarioError(Origin{shown, 1, 1}, "", "a mapping of scenario keys at the top level",
                        "an empty document");
  }
  if (documents > 1) {
    const Origin origin = second_document.is_null() ? Origin{shown, 1, 1}
                                                    : Origin{shown, second_document.line + 1, second_document.column + 1};
    throw ScenarioError(origin, "", "a single YAML document",
                        documents < DocumentCounter::kMaxDocuments ? std::to_string(documents) + " documents"
                                                                   : "at least " + std::to_string(documents) + " documents");
  }
  Tree tree = tree_from_yaml(document, MarkTranslation{shown});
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
