// scenarios/README.md must contain the key tables generated from the schema, verbatim, between
// its GENERATED KEYS markers, so the documentation cannot go stale. On a mismatch the test
// writes the corrected README into the build tree and prints the command that installs it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/scenario/scenario.hpp"

namespace bcisim::scenario {
namespace {

constexpr std::string_view kBegin = "<!-- BEGIN GENERATED KEYS -->\n";
constexpr std::string_view kEnd = "<!-- END GENERATED KEYS -->";

std::string read_file(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

TEST(Readme, KeyTablesMatchTheSchema) {
  const std::filesystem::path readme =
      std::filesystem::path(BCISIM_SOURCE_DIR) / "scenarios" / "README.md";
  const std::string text = read_file(readme);
  const std::size_t begin = text.find(kBegin);
  const std::size_t end = text.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << readme << " lacks the line " << kBegin;
  ASSERT_NE(end, std::string::npos) << readme << " lacks the line " << kEnd;
  ASSERT_LT(begin, end);

  // Appended rather than "\n" + schema_markdown(): GCC 12 gives a false -Wrestrict on the latter.
  std::string generated = "\n";
  generated += schema_markdown();
  const std::size_t body = begin + kBegin.size();
  const std::string current = text.substr(body, end - body);
  if (current != generated) {
    const std::filesystem::path expected =
        std::filesystem::path(BCISIM_BINARY_DIR) / "scenarios_README.md.expected";
    std::ofstream(expected, std::ios::binary)
        << text.substr(0, body) << generated << text.substr(end);
    ADD_FAILURE() << "scenarios/README.md is stale; regenerate it with\n  cp " << expected << " "
                  << readme << "\nExpected block:\n"
                  << generated;
  }
}

}  // namespace
}  // namespace bcisim::scenario
