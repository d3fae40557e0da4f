#pragma once
// Minimal, deterministic JSON text helpers for the kernel's event log. The kernel depends on
// nothing (DESIGN.md, "Layout"), so it does not pull in a JSON library for one line format.
#include <string>
#include <string_view>

namespace bcisim::kernel {

// Appends s as a JSON string literal (quotes and escapes included).
void append_json_string(std::string& out, std::string_view s);
// Appends the shortest decimal text that reads back to exactly v (std::to_chars); NaN and
// infinities, which JSON cannot carry, are written as null.
void append_json_number(std::string& out, double v);

}  // namespace bcisim::kernel
