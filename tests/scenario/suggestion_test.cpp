#include "engine/scenario/suggestion.hpp"

#include <gtest/gtest.h>

namespace bcisim::scenario {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("motor", "motor"), 0u);
  EXPECT_EQ(edit_distance("motr", "motor"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

TEST(ClosestMatch, OnlyWhenClose) {
  const std::vector<std::string> keys{"lambda", "delta_t", "gain", "coefficients"};
  EXPECT_EQ(closest_match("lamda", keys), "lambda");
  EXPECT_EQ(closest_match("gian", keys), "gain");
  EXPECT_EQ(closest_match("coeficients", keys), "coefficients");
  EXPECT_EQ(closest_match("deltat", keys), "delta_t");
  EXPECT_EQ(closest_match("voltage", keys), std::nullopt);
  EXPECT_EQ(closest_match("x", {"k", "points"}), std::nullopt);
}

}  // namespace
}  // namespace bcisim::scenario
