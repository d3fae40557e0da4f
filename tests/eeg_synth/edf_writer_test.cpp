// EDF+C writer, read back with eeg_synth's own reader and checked byte by byte where the
// specification fixes bytes: header fields, quantisation, clipping, TALs, padding,
// determinism, and the "no output unless closed" contract.
#include "eeg_synth/edf_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "eeg_synth/edf_reader.hpp"

namespace {

namespace fs = std::filesystem;
using bcisim::eeg::EdfOptions;
using bcisim::eeg::EdfWriter;
using bcisim::eeg::read_edf;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(BCISIM_BINARY_DIR) / "tests" / "eeg_synth" / "edf_writer_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  fs::remove(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// 3 channels: a 10 Hz sine of 50 uV, a ramp, a constant; microvolts.
Eigen::MatrixXd test_signal(std::int64_t first, std::int64_t n, double fs) {
  Eigen::MatrixXd b(3, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double t = static_cast<double>(first + j) / fs;
    b(0, j) = 50.0 * std::sin(2.0 * std::numbers::pi * 10.0 * t);
    b(1, j) = -100.0 + 7.3 * static_cast<double>(first + j) / fs;
    b(2, j) = 12.345;
  }
  return b;
}

const std::vector<std::string> kLabels = {"O1", "Oz", "O2"};

TEST(EdfWriter, HeaderFieldsFollowTheSpecification) {
  const fs::path p = scratch("header.edf");
  {
    EdfWriter w(p, kLabels, 200.0);
    w.append(test_signal(0, 600, 200.0));
    w.close();
  }
  const std::string bytes = slurp(p);
  // Fixed positions of the main header (EDF 1992).
  EXPECT_EQ(bytes.substr(0, 8), "0       ");
  EXPECT_EQ(bytes.substr(8, 80), "X X X X" + std::string(73, ' '));
  EXPECT_EQ(bytes.substr(88, 80), "Startdate 01-JAN-2000 X X bcisim" + std::string(48, ' '));
  EXPECT_EQ(bytes.substr(168, 8), "01.01.00");
  EXPECT_EQ(bytes.substr(176, 8), "00.00.00");
  EXPECT_EQ(bytes.substr(184, 8), "1280    ");
  EXPECT_EQ(bytes.substr(192, 44), "EDF+C" + std::string(39, ' '));
  EXPECT_EQ(bytes.substr(236, 8), "3       ");
  EXPECT_EQ(bytes.substr(244, 8), "1       ");
  EXPECT_EQ(bytes.substr(252, 4), "4   ");
  EXPECT_EQ(bytes.substr(256 + 3 * 16, 16), "EDF Annotations ");

  const auto rec = read_edf(p);
  EXPECT_EQ(rec.version, "0");
  EXPECT_EQ(rec.record_count, 3);
  EXPECT_EQ(rec.record_duration_s, 1.0);
  EXPECT_EQ(rec.fs_hz, 200.0);
  ASSERT_EQ(rec.signals.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    const auto& s = rec.signals[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.label, kLabels[static_cast<std::size_t>(i)]);
    EXPECT_EQ(s.physical_dimension, "uV");
    EXPECT_EQ(s.physical_min, -3200.0);
    EXPECT_EQ(s.physical_max, 3200.0);
    EXPECT_EQ(s.digital_min, -32768);
    EXPECT_EQ(s.digital_max, 32767);
    EXPECT_EQ(s.samples_per_record, 200);
  }
  EXPECT_EQ(rec.signals[3].label, "EDF Annotations");
  ASSERT_EQ(rec.record_onsets_s, (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(bytes.size(), static_cast<std::size_t>(1280 + 3 * (3 * 200 * 2 + 2 * rec.signals[3].samples_per_record)));
  // The first record's annotation signal starts with the time-keeping TAL (EDF+ 2.2.4).
  const std::size_t tal0 = 1280 + 3 * 200 * 2;
  EXPECT_EQ(bytes.substr(tal0, 5), std::string("+0\x14\x14\0", 5));
  EXPECT_FALSE(fs::exists(p.string() + ".part"));
  EXPECT_FALSE(fs::exists(p.string() + ".samples.part"));
}

TEST(EdfWriter, IdentificationAndStartFromOptions) {
  const fs::path p = scratch("ident.edf");
  EdfOptions o;
  o.patient_code = "S03";
  o.patient_sex = "F";
  o.patient_name = "simulated subject";
  o.technician = "bcisim run";
  o.start = {2024, 7, 9, 13, 5, 59};
  o.label_prefix = "EEG ";
  o.physical_min_uv = -500;
  o.physical_max_uv = 500;
  o.record_duration_s = 0.5;
  {
    EdfWriter w(p, kLabels, 256.0, o);
    w.append(test_signal(0, 128, 256.0));
    w.close();
  }
  const auto rec = read_edf(p);
  EXPECT_EQ(rec.patient_id, "S03 F X simulated_subject");
  EXPECT_EQ(rec.recording_id, "Startdate 09-JUL-2024 X bcisim_run bcisim");
  EXPECT_EQ(rec.start_date, "09.07.24");
  EXPECT_EQ(rec.start_time, "13.05.59");
  EXPECT_EQ(rec.signals[0].label, "EEG O1");
  EXPECT_EQ(rec.record_duration_s, 0.5);
  EXPECT_EQ(rec.signals[0].samples_per_record, 128);
  EXPECT_EQ(rec.fs_hz, 256.0);
  EXPECT_EQ(rec.signals[1].physical_min, -500.0);
}

TEST(EdfWriter, QuantisationErrorIsAtMostHalfAStepAndClippingIsCounted) {
  const fs::path p = scratch("quant.edf");
  EdfOptions o;
  o.physical_min_uv = -200.0;
  o.physical_max_uv = 150.0;  // asymmetric on purpose: the offset must be right too
  Eigen::MatrixXd x = test_signal(0, 1000, 200.0);
  x(0, 10) = 400.0;    // clipped high
  x(1, 20) = -1e6;     // clipped low
  x(2, 30) = 150.0;    // exactly the maximum: not clipped
  double step = 0.0;
  {
    EdfWriter w(p, kLabels, 200.0, o);
    w.append(x.leftCols(333));
    w.append(x.rightCols(667));
    step = w.step_uv();
    EXPECT_EQ(w.samples_clipped(), 2);
    EXPECT_EQ(w.samples_appended(), 1000);
    w.close();
  }
  EXPECT_DOUBLE_EQ(step, 350.0 / 65535.0);
  const auto rec = read_edf(p);
  ASSERT_EQ(rec.data.cols(), 1000);
  double worst = 0.0;
  for (Eigen::Index c = 0; c < 3; ++c)
    for (Eigen::Index j = 0; j < 1000; ++j) {
      const double want = std::clamp(x(c, j), -200.0, 150.0);
      worst = std::max(worst, std::abs(rec.data(c, j) - want));
    }
  EXPECT_LE(worst, 0.5 * step * (1 + 1e-9));
  EXPECT_EQ(rec.digital(0, 10), 32767);
  EXPECT_EQ(rec.digital(1, 20), -32768);
  EXPECT_EQ(rec.digital(2, 30), 32767);
}

TEST(EdfWriter, AnnotationsRoundTripInTheirOnsetRecord) {
  const fs::path p = scratch("annotations.edf");
  {
    EdfWriter w(p, kLabels, 200.0);
    // Added before any sample, for a later record.
    w.add_annotation(3.3, 4.0, "ssvep f=7");
    w.append(test_signal(0, 500, 200.0));
    // Added after their record was streamed (a stimulus whose duration is known at its end).
    w.add_annotation(0.125, 0.0, "fixation");
    w.add_annotation(1.0, 0.5, "mi side=right");
    w.add_annotation(1.0, 0.0, "p300 latency=0.362");  // same onset: insertion order kept
    for (int i = 0; i < 12; ++i)  // many in one record: the slot must grow to hold them all
      w.add_annotation(2.0 + 0.05 * i, 0.1, "blink n=" + std::to_string(i));
    w.append(test_signal(500, 300, 200.0));
    w.add_annotation(bcisim::kernel::Time::from_s(3), bcisim::kernel::Time::from_ms(250), "erp kind=errp");
    w.close();
  }
  const auto rec = read_edf(p);
  ASSERT_EQ(rec.record_count, 4);
  ASSERT_EQ(rec.record_onsets_s, (std::vector<double>{0, 1, 2, 3}));
  ASSERT_EQ(rec.annotations.size(), 17u);
  EXPECT_EQ(rec.annotations[0].text, "fixation");
  EXPECT_EQ(rec.annotations[0].onset_s, 0.125);
  EXPECT_EQ(rec.annotations[0].duration_s, 0.0);
  EXPECT_EQ(rec.annotations[0].record, 0);
  EXPECT_EQ(rec.annotations[1].text, "mi side=right");
  EXPECT_EQ(rec.annotations[1].duration_s, 0.5);
  EXPECT_EQ(rec.annotations[1].record, 1);
  EXPECT_EQ(rec.annotations[2].text, "p300 latency=0.362");
  for (int i = 0; i < 12; ++i) {
    const auto& a = rec.annotations[static_cast<std::size_t>(3 + i)];
    EXPECT_EQ(a.text, "blink n=" + std::to_string(i));
    EXPECT_DOUBLE_EQ(a.onset_s, 2.0 + 0.05 * i);
    EXPECT_EQ(a.record, 2);
  }
  EXPECT_EQ(rec.annotations[15].text, "erp kind=errp");
  EXPECT_EQ(rec.annotations[15].onset_s, 3.0);
  EXPECT_EQ(rec.annotations[15].duration_s, 0.25);
  EXPECT_EQ(rec.annotations[16].text, "ssvep f=7");
  EXPECT_EQ(rec.annotations[16].onset_s, 3.3);
  EXPECT_EQ(rec.annotations[16].duration_s, 4.0);
  EXPECT_EQ(rec.annotations[16].record, 3);
}

TEST(EdfWriter, PadsTheLastRecordWithZero) {
  const fs::path p = scratch("pad.edf");
  {
    EdfWriter w(p, kLabels, 200.0);
    w.append(test_signal(0, 250, 200.0));
    EXPECT_EQ(w.samples_appended(), 250);
    w.close();
  }
  const auto rec = read_edf(p);
  ASSERT_EQ(rec.record_count, 2);
  ASSERT_EQ(rec.data.cols(), 400);
  const double half_step = 3200.0 / 65535.0;
  EXPECT_LE(rec.data.rightCols(150).cwiseAbs().maxCoeff(), half_step);
  EXPECT_NEAR(rec.data(2, 249), 12.345, half_step);
}

TEST(EdfWriter, SameInputGivesIdenticalBytes) {
  auto write = [](const fs::path& p) {
    EdfWriter w(p, kLabels, 512.0);
    for (int b = 0; b < 10; ++b) {
      w.append(test_signal(512 * b, 512, 512.0));
      w.add_annotation(b + 0.1, 0.2, "stim n=" + std::to_string(b));
    }
    w.close();
  };
  const fs::path a = scratch("twice_a.edf");
  const fs::path b = scratch("twice_b.edf");
  write(a);
  write(b);
  const std::string sa = slurp(a);
  ASSERT_EQ(sa.size(), 1280u + 10u * (3u * 512u * 2u + 2u * static_cast<unsigned>(read_edf(a).signals[3].samples_per_record)));
  EXPECT_TRUE(sa == slurp(b));
}

TEST(EdfWriter, UnclosedWriterLeavesNothing) {
  const fs::path p = scratch("unclosed.edf");
  {
    EdfWriter w(p, kLabels, 200.0);
    w.append(test_signal(0, 300, 200.0));
    EXPECT_TRUE(fs::exists(p.string() + ".samples.part"));
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p.string() + ".samples.part"));
  EXPECT_FALSE(fs::exists(p.string() + ".part"));
}

TEST(EdfWriter, RejectsBadInputAndReportsIoFailure) {
  const fs::path p = scratch("bad.edf");
  EXPECT_THROW(EdfWriter(fs::path(BCISIM_BINARY_DIR) / "no_such_dir" / "x.edf", kLabels, 200.0),
               std::runtime_error);
  EXPECT_THROW(EdfWriter(p, {"a label far too long"}, 200.0), std::invalid_argument);
  EXPECT_THROW(EdfWriter(p, {"O1", "O1"}, 200.0), std::invalid_argument);
  EdfOptions tenth;
  tenth.record_duration_s = 0.1;
  EXPECT_THROW(EdfWriter(p, kLabels, 256.0, tenth), std::invalid_argument);  // 25.6 samples
  EdfOptions old;
  old.start.year = 1970;
  EXPECT_THROW(EdfWriter(p, kLabels, 200.0, old), std::invalid_argument);
  EdfWriter w(p, kLabels, 200.0);
  EXPECT_THROW(w.add_annotation(1.0, 0.0, std::string("a\x14" "b")), std::invalid_argument);
  EXPECT_THROW(w.add_annotation(-1.0, 0.0, "x"), std::invalid_argument);
  EXPECT_THROW(w.add_annotation(1.0, NAN, "x"), std::invalid_argument);
  EXPECT_THROW(w.append(Eigen::MatrixXd::Zero(2, 5)), std::invalid_argument);
  Eigen::MatrixXd nan_block = Eigen::MatrixXd::Zero(3, 2);
  nan_block(1, 1) = NAN;
  EXPECT_THROW(w.append(nan_block), std::invalid_argument);
  w.add_annotation(0.0, 0.0, "orphan");
  EXPECT_THROW(w.close(), std::logic_error);  // annotations but no data record
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
