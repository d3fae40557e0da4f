// Root-locus CSV and features JSON format (read by scripts/plot.py).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "models/plant/paper_transfer_functions.hpp"
#include "models/plant/root_locus.hpp"
#include "models/plant/root_locus_csv.hpp"

namespace bcisim::plant {
namespace {

TEST(RootLocusCsv, HeaderAndRows) {
  const TransferFunction ol(make_polynomial({1}), make_polynomial({0, 1, 1}));   // 1/(s(s+1))
  const auto locus = root_locus(ol, {0.0, 1.0});
  std::ostringstream out;
  write_root_locus_csv(out, locus);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "gain,branch,real,imag");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);   // 2 gains x 2 branches
  // K = 1: s² + s + 1 = 0 -> -0.5 ± 0.866j, full %.17g precision.
  EXPECT_NE(out.str().find("1,0,-0.5,"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("0.8660254037844386\n"), std::string::npos) << out.str();
}

TEST(RootLocusCsv, FeaturesJsonAndPath) {
  const TransferFunction ol = paper_open_loop_without_gain(DcMotorParams{}, 0.5, 1.0);
  const StabilityMargin m = stability_margin_gain(ol, 100.0);
  std::ostringstream out;
  write_root_locus_features_json(out, ol, m);
  const std::string s = out.str();
  EXPECT_NE(s.find("\"open_loop_poles\": [["), std::string::npos);
  EXPECT_NE(s.find("\"open_loop_zeros\": [[-0.5, 0]]"), std::string::npos) << s;
  EXPECT_NE(s.find("\"gain\": 4.1"), std::string::npos) << s;
  EXPECT_NE(s.find("\"ok\": true"), std::string::npos);
  EXPECT_EQ(root_locus_features_path("out/locus.csv"), "out/locus.features.json");
  EXPECT_EQ(root_locus_features_path("locus"), "locus.features.json");
}

}  // namespace
}  // namespace bcisim::plant
