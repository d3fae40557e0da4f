#include <gtest/gtest.h>

#include "models/decoders/oracle_decoder.hpp"

using namespace bcisim;
using decoders::OracleDecoder;
using decoders::OracleOptions;

TEST(OracleDecoder, PerfectTwinIsAlwaysRightWithItsLatency) {
  const OracleDecoder d = OracleDecoder::perfect({0, 1, 2, 3}, 0.25);
  kernel::RandomStream rng(kernel::StreamKey{.seed = 1, .path = "oracle"});
  for (int truth : {0, 1, 2, 3, 2, 0}) EXPECT_EQ(d.decide(truth, rng).label, truth);
  EXPECT_EQ(d.latency_s(), 0.25);
}

TEST(OracleDecoder, ErrsAtTheConfiguredRates) {
  const OracleDecoder d({0, 1, 2, 3}, OracleOptions{.accuracy = 0.8, .false_positive_rate = 0.1, .miss_share = 0.5, .latency_s = 0.1});
  kernel::RandomStream rng(kernel::StreamKey{.seed = 2, .path = "oracle"});
  const int n = 200'000;
  int right = 0, missed = 0, false_pos = 0;
  for (int i = 0; i < n; ++i) {
    const int label = d.decide(2, rng).label;
    right += label == 2;
    missed += label == 0;
    false_pos += d.decide(0, rng).label != 0;
  }
  EXPECT_NEAR(right / double(n), 0.8, 0.005);
  EXPECT_NEAR(missed / double(n), 0.1, 0.005);  // half of the 20 % errors
  EXPECT_NEAR(false_pos / double(n), 0.1, 0.005);
}

TEST(OracleDecoder, RejectsImpossibleRates) {
  EXPECT_THROW(OracleDecoder({0, 1}, OracleOptions{.accuracy = 1.5}), std::invalid_argument);
  EXPECT_THROW(OracleDecoder({0}, OracleOptions{}), std::invalid_argument);
}
