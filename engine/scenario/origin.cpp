#include "engine/scenario/origin.hpp"

namespace bcisim::scenario {

std::string to_string(const Origin& origin) {
  if (origin.line <= 0) return origin.file;
  return origin.file + ":" + std::to_string(origin.line) + ":" + std::to_string(origin.column);
}

}  // namespace bcisim::scenario
