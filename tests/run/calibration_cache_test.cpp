// The calibration cache (issue 17 part 4): an entry is trusted only when it is whole, undamaged
// (its SHA-256 matches its content) and made for the key it is read for; every other entry is
// reported on stderr in one line naming the file and the fault, and read as absent so that the
// caller recalibrates. The last test does it through the closed loop: a damaged entry between two
// runs is reported, recalibrated and rewritten, and the run's outputs are the same bytes.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/run/decoding/calibration_cache.hpp"
#include "engine/run/file_digest.hpp"
#include "engine/run/rakshit2020/experiments.hpp"
#include "engine/run/run_scenario.hpp"
#include "engine/scenario/scenario.hpp"

using namespace bcisim;

namespace {

// A fresh folder of its own under the build tree (tests may run in parallel).
std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(BCISIM_BINARY_DIR) / "tests" / ("calibration_cache_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// Content shaped like a calibrated model: numbers that must come back bit for bit.
nlohmann::json model_content() {
  return {{"model", {{"weights", {0.1, -2.5e-7, 1.0 / 3.0, -0.0, 1e300}}, {"classes", {0, 1, 2}}, {"name", "csp-lda"}}},
          {"erp_threshold", 0.7316}};
}

// The line read_cached prints for `file`.
std::string fault_line(const std::filesystem::path& file, const std::string& what) {
  return "bcisim: calibration cache: " + file.string() + ": " + what + "; recalibrating\n";
}

// read_cached with stderr captured: the result and what it printed.
std::pair<std::optional<nlohmann::json>, std::string> read_capturing(const std::filesystem::path& file, const std::string& key) {
  testing::internal::CaptureStderr();
  auto result = run::read_cached(file, key);
  return {std::move(result), testing::internal::GetCapturedStderr()};
}

const std::string kKey = "seed: 7\neeg:\n  sampling_rate: 250\nfamily: mi\nsubject: 0\nformat: 6\n";

}  // namespace

TEST(CalibrationCache, RoundTripGivesBackTheContentBitForBitAndSaysNothing) {
  const auto dir = fresh_dir("round_trip");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  run::write_cached(file, kKey, model_content());
  // The entry on disk: its format, its key in full, the SHA-256 of the content's text.
  const auto entry = nlohmann::json::parse(slurp(file));
  EXPECT_EQ(entry.at("format"), run::kCalibrationCacheFormat);
  EXPECT_EQ(entry.at("key"), kKey);
  EXPECT_EQ(entry.at("sha256"), run::sha256_hex(model_content().dump()));
  EXPECT_EQ(entry.at("content"), model_content());
  const auto [read, err] = read_capturing(file, kKey);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->dump(), model_content().dump());
  EXPECT_EQ(read->at("model").at("weights").at(2).get<double>(), 1.0 / 3.0);  // exact, not rounded
  EXPECT_TRUE(std::signbit(read->at("model").at("weights").at(3).get<double>()));
  EXPECT_EQ(err, "");
  // Written through a temporary name and renamed: nothing else is left in the folder.
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  EXPECT_EQ(files, std::vector<std::filesystem::path>{file});
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, AnAbsentEntryIsNotAFault) {
  const auto dir = fresh_dir("absent");
  const auto [read, err] = read_capturing(dir / "mi_s0_0000000000000000.json", kKey);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, "");  // not calibrated yet: nothing to report
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, ATruncatedEntryIsReportedAndRecomputed) {
  const auto dir = fresh_dir("truncated");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  run::write_cached(file, kKey, model_content());
  const std::string whole = slurp(file);
  const std::string cut = whole.substr(0, whole.size() / 2);  // a copy or a disk that gave up halfway
  spit(file, cut);
  const auto [read, err] = read_capturing(file, kKey);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, fault_line(file, "truncated (" + std::to_string(cut.size()) + " bytes, the JSON is incomplete)"));
  // An empty file is truncated too.
  spit(file, "");
  const auto [empty, empty_err] = read_capturing(file, kKey);
  EXPECT_FALSE(empty.has_value());
  EXPECT_EQ(empty_err, fault_line(file, "truncated (0 bytes, the JSON is incomplete)"));
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, NonJsonBytesAreReportedWithWhereTheyFail) {
  const auto dir = fresh_dir("not_json");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  spit(file, "{\"format\": 6 x}\n");
  const auto [read, err] = read_capturing(file, kKey);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, fault_line(file, "not JSON (parse error at byte 14 of 16)"));
  std::filesystem::remove_all(dir);
}

// Syntax that parses but holds a number beyond a double: nlohmann throws out_of_range, not
// parse_error, and that escaped the reader (found by tests/fuzz/fuzz_calibration_cache).
TEST(CalibrationCache, ANumberBeyondADoubleIsReportedNotThrown) {
  const auto dir = fresh_dir("overflow");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  spit(file, "{\"content\": {\"w\": 19e724}, \"format\": 6}\n");
  std::optional<nlohmann::json> read;
  std::string err;
  ASSERT_NO_THROW(std::tie(read, err) = read_capturing(file, kKey));
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err.rfind("bcisim: calibration cache: " + file.string() + ": not JSON nlohmann reads (", 0), 0u) << err;
  EXPECT_NE(err.find("number overflow"), std::string::npos) << err;
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, ABitFlipInTheContentThatLeavesValidJsonFailsTheChecksum) {
  const auto dir = fresh_dir("corrupted");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  run::write_cached(file, kKey, model_content());
  std::string bytes = slurp(file);
  // Flip the lowest bit of the threshold's last digit (0.7316 -> 0.7317): the entry still parses,
  // only the checksum can tell.
  const auto at = bytes.find("0.7316");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 5] = static_cast<char>(bytes[at + 5] ^ 0x01);
  spit(file, bytes);
  ASSERT_TRUE(nlohmann::json::accept(bytes));  // still valid JSON
  ASSERT_NE(bytes.find("0.7317"), std::string::npos);
  const auto [read, err] = read_capturing(file, kKey);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, fault_line(file, "checksum mismatch (content damaged)"));
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, AnEntryMadeForAnotherKeyIsRefusedWithWhereTheKeysPart) {
  // Subject 0's entry copied to subject 1's name (or a collision of the 64-bit file-name hash):
  // the content is sound, but it is not subject 1's model.
  const auto dir = fresh_dir("mismatched");
  const scenario::Scenario sc;
  const std::string key0 = run::cache_key(sc, 0, "mi");
  const std::string key1 = run::cache_key(sc, 1, "mi");
  const auto file0 = run::cache_file(dir, sc, 0, "mi");
  const auto file1 = run::cache_file(dir, sc, 1, "mi");
  ASSERT_NE(file0, file1);
  run::write_cached(file0, key0, model_content());
  std::filesystem::copy_file(file0, file1);
  // The line of the keys where they part: "subject: 0" (the keys end with family, subject, format).
  std::size_t line = 1;
  for (std::size_t i = 0; i < key0.find("\nsubject: 0"); ++i) line += key0[i] == '\n' ? 1 : 0;
  ++line;
  const auto [read, err] = read_capturing(file1, key1);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, fault_line(file1, "made for another key (first difference at key line " + std::to_string(line) +
                                       ": \"subject: 0\" here, \"subject: 1\" expected; copied, renamed or a hash collision)"));
  // The original still reads for its own key.
  const auto [own, own_err] = read_capturing(file0, key0);
  EXPECT_TRUE(own.has_value());
  EXPECT_EQ(own_err, "");
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, AnOldFormatEntryWithoutChecksumIsRecomputed) {
  // Format 5 and older: the content itself, no format, key or checksum.
  const auto dir = fresh_dir("old_format");
  const auto file = dir / "mi_s0_0123456789abcdef.json";
  spit(file, model_content().dump() + "\n");
  const auto [read, err] = read_capturing(file, kKey);
  EXPECT_FALSE(read.has_value());
  EXPECT_EQ(err, fault_line(file, "old format without checksum (written before format 6)"));
  // Another format number (a newer bcisim's entry, say) is refused by name too.
  auto entry = nlohmann::json::parse(([&] {
    run::write_cached(file, kKey, model_content());
    return slurp(file);
  })());
  entry["format"] = 7;
  spit(file, entry.dump());
  const auto [newer, newer_err] = read_capturing(file, kKey);
  EXPECT_FALSE(newer.has_value());
  EXPECT_EQ(newer_err, fault_line(file, "format 7, this bcisim reads format 6"));
  std::filesystem::remove_all(dir);
}

TEST(CalibrationCache, TheClosedLoopRecalibratesADamagedEntryAndGivesTheSameBytes) {
  // Real SSVEP and MI decoders (P300 an oracle twin, to keep it short), one subject, one trial.
  const auto cache = fresh_dir("closed_loop");
  ::setenv("BCISIM_CACHE_DIR", cache.c_str(), 1);
  const auto sc = scenario::load_scenario(std::string(BCISIM_SOURCE_DIR) + "/scenarios/rakshit2020_proposed.yaml",
                                          {"subjects.count=1", "task.trials=1", "arm.kind=none", "calibration.repetitions=7",
                                           "decoders.pso.iterations=5", "online.p300_source=oracle"});
  const auto run_capturing = [&] {
    testing::internal::CaptureStderr();
    auto out = run::execute(run::rakshit2020_experiments(), sc);
    return std::make_pair(std::move(out), testing::internal::GetCapturedStderr());
  };
  const auto [first, first_err] = run_capturing();  // calibrates and writes both entries
  EXPECT_EQ(first_err.find("calibration cache"), std::string::npos) << first_err;
  const auto mi = run::cache_file(cache, sc, 0, "mi");
  ASSERT_TRUE(std::filesystem::exists(mi));
  // Flip the lowest bit of the first fraction digit of the MI model (a digit stays a digit, and
  // one after the point keeps the number valid: still valid JSON).
  std::string bytes = slurp(mi);
  std::size_t at = bytes.find(".", bytes.find("\"content\""));
  ASSERT_NE(at, std::string::npos);
  ++at;
  ASSERT_TRUE(std::isdigit(static_cast<unsigned char>(bytes[at])));
  bytes[at] = static_cast<char>(bytes[at] ^ 0x01);
  spit(mi, bytes);
  ASSERT_TRUE(nlohmann::json::accept(bytes));  // still valid JSON

  const auto [second, second_err] = run_capturing();  // the MI model recalibrated, the SSVEP one read
  EXPECT_EQ(second_err, fault_line(mi, "checksum mismatch (content damaged)"));
  EXPECT_EQ(second.metrics.dump(), first.metrics.dump());
  EXPECT_EQ(second.trials_csv, first.trials_csv);
  // Recalibrated and rewritten: the third run reads both entries without a word.
  const auto [third, third_err] = run_capturing();
  EXPECT_EQ(third_err.find("calibration cache"), std::string::npos) << third_err;
  EXPECT_EQ(third.trials_csv, first.trials_csv);
  ::unsetenv("BCISIM_CACHE_DIR");
  std::filesystem::remove_all(cache);
}
