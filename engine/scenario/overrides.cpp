#include "engine/scenario/overrides.hpp"

#include <algorithm>
#include <yaml-cpp/yaml.h>

#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario {
namespace {

std::string option_name(int index) { return "--set[" + std::to_string(index) + "]"; }

}  // namespace

Override parse_override(std::string_view text, int index) {
  const std::string file = option_name(index);
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw ScenarioError(Origin{file, 1, 1}, "", "key.path=value",
                        "\"" + std::string(text) + "\" (no '=')");
  }
  const std::string_view key_text = text.substr(0, equals);
  if (key_text.empty()) {
    throw ScenarioError(Origin{file, 1, 1}, "", "a key path before '='", "nothing");
  }

  Override result;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key_text.find('.', start);
    const std::string_view segment =
        key_text.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    const int column = static_cast<int>(start) + 1;
    if (segment.empty()) {
      throw ScenarioError(Origin{file, 1, column}, std::string(key_text),
                          "a key name between dots", "an empty path segment");
    }
    result.path.push_back(Override::Segment{std::string(segment), column});
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }

  const int value_column = static_cast<int>(equals) + 2;
  const std::string value_text(text.substr(equals + 1));
  try {
    YAML::Node value = YAML::Load(value_text);
    result.value = tree_from_yaml(value, MarkTranslation{file, value_column - 1},
                                  std::string(key_text));
  } catch (const YAML::Exception& error) {
    // yaml-cpp's mark may lie past the value (at a NUL, or the end of the stream): the column is
    // kept within the option's text, 1 .. its length + 1.
    const int mark = error.mark.is_null() || error.mark.line > 0 ? 0 : error.mark.column;
    const int column = std::min(value_column + mark, static_cast<int>(text.size()) + 1);
    throw ScenarioError::with_message(Origin{file, 1, column}, std::string(key_text),
                                      "malformed YAML value: " + printable(error.msg));
  }
  // The empty value ("key=") has no mark; give it the value's column.
  if (result.value.kind == Tree::Kind::kNull) result.value.origin = Origin{file, 1, value_column};
  return result;
}

void apply_override(Tree& tree, const Override& override_value) {
  const std::string& file = override_value.value.origin.file;
  Tree* node = &tree;
  for (std::size_t i = 0; i < override_value.path.size(); ++i) {
    const Override::Segment& segment = override_value.path[i];
    const Origin key_origin{file, 1, segment.column};
    if (node->kind != Tree::Kind::kMap) {
      // Setting a.b where a was a scalar: a becomes a mapping; typed reading then judges it.
      *node = Tree{};
      node->kind = Tree::Kind::kMap;
      node->origin = Origin{file, 1, i == 0 ? 1 : override_value.path[i - 1].column};
    }
    MapEntry* entry = node->find(segment.key);
    if (entry == nullptr) {
      Tree empty;
      empty.kind = Tree::Kind::kMap;
      empty.origin = key_origin;
      node->entries.push_back(MapEntry{segment.key, key_origin, std::move(empty)});
      entry = &node->entries.back();
    }
    entry->key_origin = key_origin;
    if (i + 1 == override_value.path.size()) {
      entry->value = override_value.value;
    } else {
      node = &entry->value;
    }
  }
}

void apply_overrides(Tree& tree, const std::vector<std::string>& options) {
  for (std::size_t i = 0; i < options.size(); ++i) {
    apply_override(tree, parse_override(options[i], static_cast<int>(i) + 1));
  }
}

}  // namespace bcisim::scenario
