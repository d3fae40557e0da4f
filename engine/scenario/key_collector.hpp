#pragma once
// A visitor that lists the keys allowed at one level of the schema (not descending into
// sections), for unknown-key detection and suggestions.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scenario/schema.hpp"

namespace bcisim::scenario {

class KeyCollector {
 public:
  const std::vector<std::string>& names() const { return names_; }

  void number(std::string_view name, double&, const NumberSpec&) { add(name); }
  template <class Int>
  void integer(std::string_view name, Int&, const IntegerSpec<std::type_identity_t<Int>>&) {
    add(name);
  }
  void boolean(std::string_view name, bool&, const BoolSpec&) { add(name); }
  void string(std::string_view name, std::string&, const StringSpec&) { add(name); }
  template <class E>
  void enumeration(std::string_view name, E&, const EnumSpec<std::type_identity_t<E>>&) {
    add(name);
  }
  void path(std::string_view name, std::filesystem::path&, const PathSpec&) { add(name); }
  void number_list(std::string_view name, std::vector<double>&, const NumberListSpec&) {
    add(name);
  }
  void string_list(std::string_view name, std::vector<std::string>&, const StringListSpec&) {
    add(name);
  }
  template <class S>
  void section(std::string_view name, S&, const SectionSpec&) {
    add(name);
  }
  template <class S>
  void optional_section(std::string_view name, std::optional<S>&, const SectionSpec&) {
    add(name);
  }

 private:
  void add(std::string_view name) { names_.emplace_back(name); }

  std::vector<std::string> names_;
};

}  // namespace bcisim::scenario
