#include "engine/scenario/tree.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "engine/scenario/scenario_error.hpp"

namespace bcisim::scenario {

const MapEntry* Tree::find(std::string_view key) const {
  for (const MapEntry& entry : entries) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

MapEntry* Tree::find(std::string_view key) {
  for (MapEntry& entry : entries) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

void Tree::erase(std::string_view key) {
  std::erase_if(entries, [key](const MapEntry& entry) { return entry.key == key; });
}

namespace {

Origin origin_of(const YAML::Mark& mark, const MarkTranslation& translation) {
  if (mark.is_null()) return Origin{translation.file, 1, 1 + translation.column_offset};
  return Origin{translation.file, mark.line + 1, mark.column + 1 + translation.column_offset};
}

}  // namespace

Tree tree_from_yaml(const YAML::Node& node, const MarkTranslation& translation,
                    const std::string& key_path) {
  Tree tree;
  tree.origin = origin_of(node.Mark(), translation);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      tree.kind = Tree::Kind::kNull;
      break;
    case YAML::NodeType::Scalar:
      tree.kind = Tree::Kind::kScalar;
      tree.scalar = node.Scalar();
      // yaml-cpp tags plain scalars "?" and quoted ones "!".
      tree.quoted = node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
      break;
    case YAML::NodeType::Sequence: {
      tree.kind = Tree::Kind::kSequence;
      int index = 0;
      for (const YAML::Node& item : node) {
        tree.items.push_back(
            tree_from_yaml(item, translation, key_path + "[" + std::to_string(index++) + "]"));
      }
      break;
    }
    case YAML::NodeType::Map:
      tree.kind = Tree::Kind::kMap;
      for (const auto& pair : node) {
        // Copies: the pair is a proxy and its nodes are cheap handles.
        const YAML::Node key = pair.first;
        const YAML::Node value_node = pair.second;
        const Origin key_origin = origin_of(key.Mark(), translation);
        if (!key.IsScalar()) {
          throw ScenarioError(key_origin, key_path, "a key name", "a non-scalar key");
        }
        const std::string path = join_key_path(key_path, key.Scalar());
        if (const MapEntry* first = tree.find(key.Scalar())) {
          throw ScenarioError::with_message(
              key_origin, path,
              "duplicate key '" + key.Scalar() + "' (first defined at line " +
                  std::to_string(first->key_origin.line) + ")");
        }
        Tree value = tree_from_yaml(value_node, translation, path);
        // An empty value ("key:" then a newline) is marked at the next token, often on the
        // next line; the key's own position is what the user wants to see.
        if (value.kind == Tree::Kind::kNull && value.origin.line != key_origin.line) {
          value.origin = key_origin;
        }
        tree.entries.push_back(MapEntry{key.Scalar(), key_origin, std::move(value)});
      }
      break;
  }
  return tree;
}

std::string join_key_path(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return std::string(prefix) + "." + std::string(key);
}

std::string describe(const Tree& node) {
  switch (node.kind) {
    case Tree::Kind::kNull:
      return "nothing (null)";
    case Tree::Kind::kScalar:
      // Escaped and cut: a multi-line or binary scalar must not split the message (printable()).
      if (!node.quoted) return printable(node.scalar);
      {
        std::string quoted = "\"";  // appended, not "\"" + s: GCC 12's -Wrestrict misfires on that
        quoted += printable(node.scalar);
        quoted += '"';
        return quoted;
      }
    case Tree::Kind::kSequence:
      return "a list";
    case Tree::Kind::kMap:
      return "a mapping";
  }
  return {};
}

Origin origin_of_key(const Tree& root, std::string_view key_path) {
  const Tree* node = &root;
  Origin origin = root.origin;
  while (!key_path.empty()) {
    const auto dot = key_path.find('.');
    const std::string_view key = key_path.substr(0, dot);
    const MapEntry* entry = node->kind == Tree::Kind::kMap ? node->find(key) : nullptr;
    if (entry == nullptr) break;
    node = &entry->value;
    origin = node->origin;
    key_path = dot == std::string_view::npos ? std::string_view{} : key_path.substr(dot + 1);
  }
  return origin;
}

}  // namespace bcisim::scenario
