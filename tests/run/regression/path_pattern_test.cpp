// Glob patterns of results/baselines/tolerances.yaml: '*' stays within a path segment, '**'
// crosses segments; text globs (scenario names, trials.csv cells) have no segments.
#include <gtest/gtest.h>

#include "engine/run/regression/path_pattern.hpp"

using bcisim::run::regression::matches_pattern;
using bcisim::run::regression::matches_text_glob;

TEST(PathPattern, LiteralPathsMatchOnlyThemselves) {
  EXPECT_TRUE(matches_pattern("control.ess_pct.mean", "control.ess_pct.mean"));
  EXPECT_FALSE(matches_pattern("control.ess_pct.mean", "control.ess_pct.median"));
  EXPECT_FALSE(matches_pattern("control.ess_pct", "control.ess_pct.mean"));
}

TEST(PathPattern, OneStarStaysInsideOneSegment) {
  EXPECT_TRUE(matches_pattern("control.*.mean", "control.ess_pct.mean"));
  EXPECT_FALSE(matches_pattern("control.*.mean", "control.a.b.mean"));
  EXPECT_FALSE(matches_pattern("*.mean", "per_subject[0].control.ess_pct.mean"));
  EXPECT_TRUE(matches_pattern("per_subject[*].control.success_pct", "per_subject[12].control.success_pct"));
  EXPECT_FALSE(matches_pattern("per_subject[*].control.success_pct", "per_subject[1][2].control.success_pct"));
}

TEST(PathPattern, TwoStarsCrossSegments) {
  EXPECT_TRUE(matches_pattern("**.mean", "per_subject[0].control.ess_pct.mean"));
  EXPECT_TRUE(matches_pattern("files/**", "files/s00/eeg.edf"));
  EXPECT_TRUE(matches_pattern("**", "anything.at[3].all"));
  EXPECT_FALSE(matches_pattern("files/**", "control.files"));
}

TEST(PathPattern, TextGlobStarMatchesDotsToo) {
  EXPECT_TRUE(matches_text_glob("failed*", "failed: joint j2n6s300_joint_2 reached its upper limit 2.35 rad at t = 29.3 s"));
  EXPECT_FALSE(matches_pattern("failed*", "failed: limit 2.35 rad"));  // the path glob would stop at '.'
  EXPECT_TRUE(matches_text_glob("closed_loop_*", "closed_loop_proposed_oracle"));
  EXPECT_FALSE(matches_text_glob("closed_loop_*", "decoders"));
  EXPECT_TRUE(matches_text_glob("*", ""));
  EXPECT_FALSE(matches_text_glob("a", ""));
}
