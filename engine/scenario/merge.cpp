#include "engine/scenario/merge.hpp"

namespace bcisim::scenario {

Tree deep_merge(Tree base, const Tree& over) {
  if (base.kind != Tree::Kind::kMap || over.kind != Tree::Kind::kMap) return over;
  for (const MapEntry& entry : over.entries) {
    if (MapEntry* existing = base.find(entry.key)) {
      existing->value = deep_merge(std::move(existing->value), entry.value);
      existing->key_origin = entry.key_origin;
    } else {
      base.entries.push_back(entry);
    }
  }
  // Missing-key errors point at the mapping of the file being loaded.
  base.origin = over.origin;
  return base;
}

}  // namespace bcisim::scenario
