#pragma once
// Where a configuration value came from, for error messages (DESIGN.md, "Programs and files":
// a bad input names file:line:col).

#include <string>

namespace bcisim::scenario {

struct Origin {
  // The file as shown to the user (the path given on the command line, or an `extends` target
  // joined to the including file's folder), or "--set[N]" for the N-th command-line override.
  std::string file;
  int line = 0;    // 1-based; 0 when no position is known (the file could not be opened)
  int column = 0;  // 1-based

  bool operator==(const Origin&) const = default;
};

// "file:line:col", or "file" alone when the line is unknown.
std::string to_string(const Origin& origin);

}  // namespace bcisim::scenario
