// The EDF reader against header fields that no writer should produce but a file may hold
// (issue 17; the classes tests/fuzz/fuzz_edf_reader found or was written against): each is
// refused with std::runtime_error naming the file and the field, before anything is allocated
// for it, instead of undefined behaviour (a double beyond int64 cast, a product of two header
// fields overflowing 64 bits) or a non-finite value reaching the data.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "eeg_synth/edf_reader.hpp"
#include "eeg_synth/edf_writer.hpp"

namespace {

namespace fs = std::filesystem;
using bcisim::eeg::read_edf;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(BCISIM_BINARY_DIR) / "tests" / "eeg_synth" / "edf_reader_test";
  fs::create_directories(dir);
  return dir / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A valid EDF+C file of bcisim's writer: 2 channels at 100 Hz, 3 records of 1 s, and an
// annotation in record 2 (so the annotation signal has room to spare in records 0 and 1).
// Each test writes its own copy: ctest runs the tests of this file in parallel processes.
std::string valid_file() {
  const fs::path p = scratch(std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + "_valid.edf");
  {
    bcisim::eeg::EdfWriter w(p, {"C3", "C4"}, 100.0);
    w.add_annotation(2.5, 0.5, "cue left hand");
    w.append(Eigen::MatrixXd::Constant(2, 300, 5.0));
    w.close();
  }
  return slurp(p);
}

// Field offsets (EDF 1992): the main header, then each signal field for all ns signals.
constexpr std::size_t kRecordCount = 236, kRecordDuration = 244;
constexpr std::size_t kSignals = 3;  // C3, C4, EDF Annotations
constexpr std::size_t kPhysicalMin = 256 + kSignals * (16 + 80 + 8);
constexpr std::size_t kDigitalMin = kPhysicalMin + 2 * kSignals * 8;
constexpr std::size_t kSamplesPerRecord = kDigitalMin + 2 * kSignals * 8 + kSignals * 80;

std::string with_field(std::string bytes, std::size_t offset, const std::string& value) {
  std::string padded = value;
  padded.resize(8, ' ');
  bytes.replace(offset, 8, padded);
  return bytes;
}

// read_edf of `bytes` must throw, naming the file and `field`.
void expect_refused(const std::string& bytes, const std::string& field, const std::string& name) {
  const fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << bytes;
  try {
    (void)read_edf(p);
    ADD_FAILURE() << name << ": read without error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(p.string()), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
  }
}

}  // namespace

TEST(EdfReader, TheValidFileReadsBack) {
  const fs::path p = scratch("valid_copy.edf");
  std::ofstream(p, std::ios::binary) << valid_file();
  const auto rec = read_edf(p);
  EXPECT_EQ(rec.record_count, 3);
  EXPECT_EQ(rec.data.rows(), 2);
  EXPECT_EQ(rec.data.cols(), 300);
  // Within half a quantisation step of the writer's scaling.
  const auto& c4 = rec.signals[1];
  const double step = (c4.physical_max - c4.physical_min) / (c4.digital_max - c4.digital_min);
  EXPECT_NEAR(rec.data(1, 299), 5.0, step / 2);
  ASSERT_EQ(rec.annotations.size(), 1u);
  EXPECT_EQ(rec.annotations[0].text, "cue left hand");
}

TEST(EdfReader, ARecordCountBeyondTheFileIsRefusedWithoutOverflowOrAllocation) {
  // 99999999 records of 2 x 100 x 2 + annotation bytes: more than the file, and a product that
  // would need 2e10 samples allocated; larger samples per record make it overflow 64 bits.
  expect_refused(with_field(valid_file(), kRecordCount, "99999999"), "data records", "many_records.edf");
  std::string huge = with_field(valid_file(), kRecordCount, "99999999");
  for (std::size_t s = 0; s < kSignals; ++s) huge = with_field(huge, kSamplesPerRecord + 8 * s, "99999999");
  expect_refused(huge, "data records", "overflowing_records.edf");
}

TEST(EdfReader, NonFiniteOrOutOfRangeNumbersAreRefused) {
  // std::from_chars reads "inf" and "nan"; an EDF field holds ASCII decimals only.
  expect_refused(with_field(valid_file(), kPhysicalMin, "nan"), "physical minimum", "nan_physical.edf");
  expect_refused(with_field(valid_file(), kPhysicalMin + 8, "-inf"), "physical minimum", "inf_physical.edf");
  // 1e300 is finite but no integer: casting it to int64 is undefined behaviour.
  expect_refused(with_field(valid_file(), kDigitalMin, "1e300"), "digital minimum", "huge_digital.edf");
  expect_refused(with_field(valid_file(), kRecordCount, "inf"), "number of data records", "inf_records.edf");
}

TEST(EdfReader, ARecordDurationGivingNoFiniteRateIsRefused) {
  expect_refused(with_field(valid_file(), kRecordDuration, "1e-320"), "record duration", "tiny_duration.edf");
  expect_refused(with_field(valid_file(), kRecordDuration, "-1"), "record duration", "negative_duration.edf");
}

TEST(EdfReader, ANonFiniteAnnotationOnsetIsRefused) {
  std::string bytes = valid_file();
  // The first record's time-keeping TAL "+0\x14\x14\x00" is followed by padding zeros; make
  // its onset "+inf" in the same number of bytes.
  const std::string keeping("+0\x14\x14\0\0\0", 7);
  const std::size_t tal = bytes.find(keeping);
  ASSERT_NE(tal, std::string::npos);
  bytes.replace(tal, keeping.size(), std::string("+inf\x14\x14\0", 7));
  expect_refused(bytes, "bad TAL time", "inf_onset.edf");
}
