// Every leaf of a metrics.json under one path, in document order.
#include <gtest/gtest.h>

#include "engine/run/regression/metric_leaves.hpp"

using bcisim::run::regression::metric_leaves;
using nlohmann::ordered_json;

TEST(MetricLeaves, ObjectsArraysAndScalarsInDocumentOrder) {
  const auto doc = ordered_json::parse(R"({"z": 1, "control": {"ess_pct": {"mean": 2.5, "n": 3}}, "per_subject": [{"a": true}, {"a": null}], "s": "x"})");
  const auto leaves = metric_leaves(doc);
  ASSERT_EQ(leaves.size(), 6u);
  EXPECT_EQ(leaves[0].path, "z");
  EXPECT_EQ(leaves[1].path, "control.ess_pct.mean");
  EXPECT_EQ(leaves[1].value.get<double>(), 2.5);
  EXPECT_EQ(leaves[2].path, "control.ess_pct.n");
  EXPECT_EQ(leaves[3].path, "per_subject[0].a");
  EXPECT_EQ(leaves[4].path, "per_subject[1].a");
  EXPECT_TRUE(leaves[4].value.is_null());
  EXPECT_EQ(leaves[5].path, "s");
}

TEST(MetricLeaves, KeysWithDotsAreQuotedSoEveryPathNamesOneLeaf) {
  const auto doc = ordered_json::parse(R"({"a.b": 1, "a": {"b": 2}, "ref": {"CCA (3 harmonics) + LDA": {"ca": 3}}})");
  const auto leaves = metric_leaves(doc);
  ASSERT_EQ(leaves.size(), 3u);
  EXPECT_EQ(leaves[0].path, "[\"a.b\"]");
  EXPECT_EQ(leaves[1].path, "a.b");
  EXPECT_EQ(leaves[2].path, "ref.CCA (3 harmonics) + LDA.ca");
}

TEST(MetricLeaves, EmptyContainersAreLeavesSoTheirChangeShows) {
  const auto leaves = metric_leaves(ordered_json::parse(R"({"list": [], "map": {}})"));
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_TRUE(leaves[0].value.is_array());
  EXPECT_TRUE(leaves[1].value.is_object());
}
