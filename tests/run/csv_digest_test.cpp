// The CSV files of an output directory read back field for field, and the SHA-256 digests of
// output files (FIPS 180-2 test vectors; coreutils' sha256sum as an independent oracle).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/run/csv.hpp"
#include "engine/run/file_digest.hpp"

using namespace bcisim::run;

TEST(Csv, FieldsWithCommasQuotesAndLineBreaksRoundTrip) {
  EXPECT_EQ(csv_field("ok"), "ok");
  EXPECT_EQ(csv_field("reference:CSP + LDA, whole window"), "\"reference:CSP + LDA, whole window\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  const std::vector<std::string> fields = {"a,b", "q\"q", "line\nbreak", "", "plain"};
  std::string text = "c1,c2,c3,c4,c5\n";
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) text += ',';
    text += csv_field(fields[i]);
  }
  text += "\n";
  const CsvTable t = parse_csv(text, "t.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0], fields);
  EXPECT_EQ(t.column("c3"), 2u);
  EXPECT_EQ(t.column("nope"), CsvTable::npos);
}

TEST(Csv, CrLfAndAMissingLastLineEndAreAccepted) {
  const CsvTable t = parse_csv("a,b\r\n1,2\r\n3,4", "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], "4");
}

TEST(Csv, MalformedTextIsAnErrorNamingTheLine) {
  auto error = [](const std::string& text) {
    try {
      parse_csv(text, "t.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("a,b\n1,2\n3\n"), "t.csv:3: 1 fields, the header has 2");
  EXPECT_EQ(error("a,b\n\"1,2\n"), "t.csv:2: a quoted field is not closed");
  EXPECT_EQ(error("a,b\nx\"y\",2\n"), "t.csv:2: a quote inside an unquoted field");
  EXPECT_EQ(error(""), "t.csv: no header row");
}

TEST(FileDigest, Sha256MatchesTheStandardTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(FileDigest, AFilesDigestIsWhatSha256sumPrints) {
  const auto file = std::filesystem::path(BCISIM_BINARY_DIR) / "test-scratch" / "digest" / "bytes.bin";
  std::filesystem::create_directories(file.parent_path());
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 131) % 256));  // crosses the 64 KiB read buffer
  std::ofstream(file, std::ios::binary) << bytes;
  const std::string ours = sha256_hex_of_file(file);
  EXPECT_EQ(ours, sha256_hex(bytes));
  FILE* pipe = popen(("sha256sum " + file.string()).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 128> line{};
  ASSERT_NE(fgets(line.data(), line.size(), pipe), nullptr);
  pclose(pipe);
  EXPECT_EQ(std::string(line.data()).substr(0, 64), ours);
  EXPECT_THROW(sha256_hex_of_file(file.parent_path() / "absent"), std::runtime_error);
}
