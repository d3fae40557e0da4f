#pragma once
// Deep merge for `extends`: the including file is laid over the file it extends.

#include "engine/scenario/tree.hpp"

namespace bcisim::scenario {

// Mappings merge key by key (recursively; keys keep the base's order, new keys are appended);
// scalars, lists and nulls of `over` replace what `base` had. Every node keeps the origin of the
// file that supplied it, so errors report that file's own line:col.
Tree deep_merge(Tree base, const Tree& over);

}  // namespace bcisim::scenario
