// The string_list field kind (channel names): choices, uniqueness, size, round trip, docs.
#include <gtest/gtest.h>

#include <array>
#include <string_view>
#include <vector>

#include "engine/scenario/documenter.hpp"
#include "engine/scenario/load_config.hpp"
#include "engine/scenario/writer.hpp"
#include "tests/scenario/test_support.hpp"

namespace bcisim::scenario::string_list_test {

inline constexpr std::array<std::string_view, 4> kNames{"Fz", "Cz", "Pz", "O1"};

struct Config {
  std::vector<std::string> channels{"Cz", "Pz"};
  std::vector<std::string> tags;
  std::string reference = "Cz";
  bool operator==(const Config&) const = default;
};

template <class V>
void visit_fields(V& v, Config& c) {
  v.string_list("channels", c.channels,
                {.choices = kNames, .unique = true, .min_size = 1, .max_size = 3, .doc = "Electrodes"});
  v.string_list("tags", c.tags, {.doc = "Anything"});
  v.string("reference", c.reference, {.choices = kNames, .doc = "One electrode"});
}

namespace {

using testing::error_of;
using testing::ScratchDir;

class StringListTest : public ::testing::Test {
 protected:
  Config load(std::string_view text, const std::vector<std::string>& sets = {}) {
    scratch_.write("c.yaml", text);
    return load_config<Config>(scratch_.path() / "c.yaml", sets);
  }
  std::string load_error(std::string_view text, const std::vector<std::string>& sets = {}) {
    return error_of([&] { load(text, sets); });
  }
  std::string file() const { return (scratch_.path() / "c.yaml").generic_string(); }
  ScratchDir scratch_;
};

TEST_F(StringListTest, ReadsListsAndDefaults) {
  EXPECT_EQ(load("tags: [a, 'b c']\n").channels, (std::vector<std::string>{"Cz", "Pz"}));
  EXPECT_EQ(load("tags: [a, 'b c']\n").tags, (std::vector<std::string>{"a", "b c"}));
  EXPECT_EQ(load("channels: [O1, Fz]\n").channels, (std::vector<std::string>{"O1", "Fz"}));
  EXPECT_EQ(load("tags: []\n", {"channels=[Pz]"}).channels, (std::vector<std::string>{"Pz"}));
}

TEST_F(StringListTest, UnknownElementIsReportedAtTheElement) {
  EXPECT_EQ(load_error("channels: [Cz, C9]\n"), file() + ":1:16: channels[1]: expected one of Fz, Cz, Pz, O1, got C9 (did you mean 'Cz'?)");
}

TEST_F(StringListTest, StringWithChoices) {
  EXPECT_EQ(load("reference: O1\n").reference, "O1");
  EXPECT_EQ(load_error("reference: X1\n"), file() + ":1:12: reference: expected one of Fz, Cz, Pz, O1, got X1 (did you mean 'O1'?)");
  EXPECT_EQ(load_error("reference: Xyz9\n"), file() + ":1:12: reference: expected one of Fz, Cz, Pz, O1, got Xyz9");  // nothing close
  EXPECT_NE(document_config<Config>().find("| `reference` | One electrode |  | `\"Cz\"` | `Fz`, `Cz`, `Pz`, `O1` |"), std::string::npos)
      << document_config<Config>();
}

TEST_F(StringListTest, DuplicateElementIsAnError) {
  EXPECT_EQ(load_error("channels: [Cz, Fz, Cz]\n"),
            file() + ":1:20: channels[2]: expected no element twice (it is element 0 too), got Cz");
}

TEST_F(StringListTest, ShapeErrors) {
  EXPECT_EQ(load_error("channels: Cz\n"),
            file() + ":1:11: channels: expected a list of distinct strings with 1 to 3 elements, each one of Fz, Cz, Pz, O1, got Cz");
  EXPECT_EQ(load_error("channels: [Fz, Cz, Pz, O1]\n").find(file() + ":1:11: channels: expected a list of distinct strings with 1 to 3"), 0u);
  EXPECT_EQ(load_error("channels: [[Fz]]\n").find(file() + ":1:12: channels[0]: expected one of"), 0u);
}

TEST_F(StringListTest, RoundTripAndDocs) {
  const Config c = load("channels: [O1]\ntags: ['x: y', z]\n");
  const std::string text = write_config(c);
  EXPECT_EQ(text, "channels: [\"O1\"]\ntags: [\"x: y\", \"z\"]\nreference: \"Cz\"\n");
  scratch_.write("r.yaml", text);
  EXPECT_EQ(load_config<Config>(scratch_.path() / "r.yaml"), c);
  const std::string md = document_config<Config>();
  EXPECT_NE(md.find("| `channels` | Electrodes |  | `[Cz, Pz]` | a list of distinct strings with 1 to 3 elements, each one of Fz, Cz, Pz, O1 |"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace bcisim::scenario::string_list_test
