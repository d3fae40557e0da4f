// The field kinds not used by the Scenario of this issue (path, number list, optional section,
// unbounded integer), on a test-only configuration read with the same generic machinery.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <vector>

#include "engine/scenario/documenter.hpp"
#include "engine/scenario/load_config.hpp"
#include "engine/scenario/writer.hpp"
#include "tests/scenario/test_support.hpp"

namespace bcisim::scenario::fields_test {

struct Extra {
  double x = 1;
  bool operator==(const Extra&) const = default;
};

template <class V>
void visit_fields(V& v, Extra& c) {
  v.number("x", c.x, {.doc = "Any number"});
}

struct Config {
  std::filesystem::path file;
  std::vector<double> weights{1, 2};
  std::optional<Extra> extra;
  std::int64_t count = 0;
  bool operator==(const Config&) const = default;
};

template <class V>
void visit_fields(V& v, Config& c) {
  v.path("file", c.file, {.doc = "A data file"});
  v.number_list("weights", c.weights,
                {.unit = "kg", .min = 0, .min_size = 1, .max_size = 4, .doc = "Masses"});
  v.optional_section("extra", c.extra, {.doc = "Extra settings."});
  v.integer("count", c.count, {.doc = "A count"});
}

namespace {

using testing::data_dir;
using testing::error_of;
using testing::ScratchDir;

class FieldsTest : public ::testing::Test {
 protected:
  FieldsTest() : file_(scratch_.path() / "c.yaml") {}
  Config load(std::string_view text, const std::vector<std::string>& sets = {}) {
    scratch_.write("c.yaml", text);
    return load_config<Config>(file_, sets);
  }
  std::string load_error(std::string_view text, const std::vector<std::string>& sets = {}) {
    return error_of([&] { load(text, sets); });
  }
  std::string file() const { return file_.generic_string(); }

  ScratchDir scratch_;
  std::filesystem::path file_;
};

TEST_F(FieldsTest, DefaultsWhenAbsent) {
  const Config config = load("count: 3\n");
  EXPECT_EQ(config.count, 3);
  EXPECT_TRUE(config.file.empty());
  EXPECT_EQ(config.weights, (std::vector<double>{1, 2}));
  EXPECT_FALSE(config.extra.has_value());
}

TEST_F(FieldsTest, PathIsResolvedRelativeToTheScenarioFile) {
  scratch_.write("data/target.txt", "x");
  const Config config = load("file: data/target.txt\n");
  EXPECT_EQ(config.file, std::filesystem::absolute(scratch_.path() / "data/target.txt")
                             .lexically_normal());
  EXPECT_TRUE(config.file.is_absolute());
}

TEST_F(FieldsTest, PathInAnExtendedFileIsRelativeToThatFile) {
  scratch_.write("sub/base.yaml", "file: ../data/target.txt\n");
  scratch_.write("data/target.txt", "x");
  const Config config = load("extends: sub/base.yaml\n");
  EXPECT_EQ(config.file, std::filesystem::absolute(scratch_.path() / "data/target.txt")
                             .lexically_normal());
}

TEST_F(FieldsTest, PathFromSetIsRelativeToTheWorkingFolder) {
  const std::string absolute = (data_dir() / "target.txt").generic_string();
  EXPECT_EQ(load("count: 1\n", {"file=" + absolute}).file,
            std::filesystem::path(absolute).lexically_normal());
}

TEST_F(FieldsTest, MissingPathTarget) {
  const std::string message = load_error("count: 1\nfile: nothing_here.txt\n");
  EXPECT_EQ(message, file() +
                         ":2:7: file: expected the path of an existing file (relative to the "
                         "scenario file), got \"nothing_here.txt\" (" +
                         (scratch_.path() / "nothing_here.txt").generic_string() +
                         ": no such file)");
}

TEST_F(FieldsTest, NumberList) {
  EXPECT_EQ(load("weights: [0.5, 1e-3, 2]\n").weights, (std::vector<double>{0.5, 1e-3, 2}));
  EXPECT_EQ(load("weights:\n  - 4\n").weights, (std::vector<double>{4}));
  EXPECT_EQ(load("count: 1\n", {"weights=[3, 4]"}).weights, (std::vector<double>{3, 4}));
}

TEST_F(FieldsTest, NumberListElementErrorsPointAtTheElement) {
  EXPECT_EQ(load_error("weights: [1, -2]\n"),
            file() + ":1:14: weights[1]: expected a number >= 0 (kg), got -2");
  EXPECT_EQ(load_error("count: 1\n", {"weights=[1, x]"}),
            "--set[1]:1:13: weights[1]: expected a number >= 0 (kg), got x");
}

TEST_F(FieldsTest, NumberListShapeErrors) {
  EXPECT_EQ(load_error("weights: []\n"),
            file() + ":1:10: weights: expected a list of numbers >= 0 (kg) with 1 to 4 "
                     "elements, got a list of 0 elements");
  EXPECT_EQ(load_error("weights: 3\n"),
            file() + ":1:10: weights: expected a list of numbers >= 0 (kg) with 1 to 4 "
                     "elements, got 3");
}

TEST_F(FieldsTest, OptionalSection) {
  EXPECT_EQ(load("extra:\n  x: 5\n").extra, (Extra{5}));
  EXPECT_EQ(load("extra: {}\n").extra, (Extra{1}));
  EXPECT_EQ(load("count: 1\n", {"extra.x=2"}).extra, (Extra{2}));
  EXPECT_EQ(load_error("extra:\n  y: 5\n"),
            file() + ":2:3: extra.y: unknown key 'y'; allowed here: x");
}

TEST_F(FieldsTest, NullRemovesAnOptionalSectionOfTheBase) {
  scratch_.write("base.yaml", "extra:\n  x: 5\n");
  EXPECT_FALSE(load("extends: base.yaml\nextra: null\n").extra.has_value());
  EXPECT_EQ(load("extends: base.yaml\n").extra, (Extra{5}));
}

TEST_F(FieldsTest, ListsReplaceInsteadOfMerging) {
  scratch_.write("base.yaml", "weights: [1, 2, 3]\n");
  EXPECT_EQ(load("extends: base.yaml\nweights: [9]\n").weights, (std::vector<double>{9}));
}

TEST_F(FieldsTest, IntegerSyntax) {
  EXPECT_EQ(load("count: +12\n").count, 12);
  EXPECT_EQ(load("count: -9223372036854775808\n").count, INT64_MIN);
  EXPECT_EQ(load("count: 2e3\n").count, 2000);
  EXPECT_EQ(load_error("count: 9223372036854775808\n"),
            file() + ":1:8: count: expected an integer, got 9223372036854775808");
  EXPECT_EQ(load_error("count: \"3\"\n"), file() + ":1:8: count: expected an integer, got \"3\"");
}

TEST_F(FieldsTest, RoundTripThroughTheWriter) {
  scratch_.write("target.txt", "x");
  const Config config = load("file: target.txt\nweights: [0.1, 0.30000000000000004]\nextra:\n  x: -0.5\n");
  const std::string text = write_config(config);
  EXPECT_EQ(text, "file: " + quote_yaml(config.file.generic_string()) +
                      "\n"
                      "weights: [0.1, 0.30000000000000004]  # kg\n"
                      "extra:\n"
                      "  x: -0.5\n"
                      "count: 0\n");
  const std::filesystem::path again = scratch_.path() / "elsewhere" / "resolved.yaml";
  scratch_.write("elsewhere/resolved.yaml", text);
  EXPECT_EQ(load_config<Config>(again), config);
}

TEST_F(FieldsTest, DocumenterCoversEveryKind) {
  const std::string markdown = document_config<Config>();
  EXPECT_NE(markdown.find("| `weights` | Masses | `kg` | `[1, 2]` | a list of numbers >= 0 with "
                          "1 to 4 elements |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("| `extra` | Extra settings. |  | absent | optional section, see "
                          "`extra` |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("### `extra`"), std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| `extra.x` | Any number |  | `1` | any number |"), std::string::npos)
      << markdown;
}

}  // namespace
}  // namespace bcisim::scenario::fields_test
