// Writes EDF+ files with known signals and annotations for test_edf_oracle.py, which reads them
// with mne.io.read_raw_edf (an independent EDF+ reader) and compares with the JSON sidecars.
//
//   edf_oracle_write OUT_DIR     writes OUT_DIR/edf_<fs>.edf and OUT_DIR/edf_<fs>.json for
//                                fs = 200 and 512 Hz (19 channels of the 10-20 system, 10 s)
//
// Sidecar: {"fs_hz", "labels", "physical_min_uv", "physical_max_uv", "step_uv",
//           "samples_clipped", "samples_uv": [[channel 0 ...], ...],
//           "annotations": [{"onset_s", "duration_s", "text"}, ...]}  (numbers round-trip exact)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "eeg_synth/edf_writer.hpp"
#include "engine/kernel/json_text.hpp"

namespace {

using bcisim::kernel::append_json_number;
using bcisim::kernel::append_json_string;

const std::vector<std::string> kLabels = {"Fp1", "Fp2", "FPz", "Fz", "F3", "F4", "F7",
                                          "F8",  "C3",  "C4",  "Cz", "T7", "T8", "P3",
                                          "P4",  "Pz",  "O1",  "O2", "Oz"};

struct Annotation {
  double onset_s, duration_s;
  std::string text;
};

// Channel c, sample k: sinusoids of different frequency/amplitude/phase on most channels, a
// ramp over nearly the full physical range on two of them (exercises every digital code
// region, including both ends), a constant on one.
double sample_uv(std::size_t c, std::int64_t k, double fs) {
  const double t = static_cast<double>(k) / fs;
  if (c == 3) return -3150.0 + 6300.0 * t / 10.0;  // Fz: slow ramp -3150 .. +3150 uV
  if (c == 12) return 25.0 * (std::fmod(t, 1.0) * 2.0 - 1.0);  // T8: 1 Hz sawtooth, 25 uV
  if (c == 7) return -42.125;                                   // F8: constant
  const double f = 1.0 + 1.7 * static_cast<double>(c);          // 1 .. 31.6 Hz, below fs/2
  const double a = 5.0 + 3.0 * static_cast<double>(c);
  return a * std::sin(2.0 * std::numbers::pi * f * t + 0.3 * static_cast<double>(c)) +
         0.5 * a * std::sin(2.0 * std::numbers::pi * 2.0 * f * t);
}

void write_case(const std::filesystem::path& dir, int fs) {
  const std::int64_t n = 10 * fs;
  const std::vector<Annotation> annotations = {
      {0.0, 1.0, "fixation"},       {1.5, 4.0, "ssvep f=7"},
      {2.25, 0.0, "blink triple"},  {3.0, 2.5, "mi side=right"},
      {5.362, 0.0, "p300 latency=0.362"}, {5.362, 0.0, "crossing link=2"},
      {7.125, 0.8, "chewing"},      {9.75, 0.0, "end"}};
  const std::filesystem::path edf = dir / ("edf_" + std::to_string(fs) + ".edf");
  bcisim::eeg::EdfWriter w(edf, kLabels, fs);
  Eigen::MatrixXd all(static_cast<Eigen::Index>(kLabels.size()), n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (std::size_t c = 0; c < kLabels.size(); ++c)
      all(static_cast<Eigen::Index>(c), j) = sample_uv(c, j, fs);
  // Blocks of an awkward size (not a divisor of the record length) and annotations interleaved,
  // some added long after their record was streamed.
  const Eigen::Index block = 37;
  std::size_t next = 0;
  for (Eigen::Index j = 0; j < n; j += block) {
    w.append(all.middleCols(j, std::min<Eigen::Index>(block, n - j)));
    if (next < annotations.size() && j > 3 * fs) {
      // The first few only now (after ~3 s of samples), then one per block.
      const auto& a = annotations[next++];
      w.add_annotation(a.onset_s, a.duration_s, a.text);
    }
  }
  while (next < annotations.size()) {
    const auto& a = annotations[next++];
    w.add_annotation(a.onset_s, a.duration_s, a.text);
  }
  w.close();

  std::string j = "{\"fs_hz\": ";
  append_json_number(j, fs);
  j += ", \"labels\": [";
  for (std::size_t c = 0; c < kLabels.size(); ++c) {
    if (c) j += ", ";
    append_json_string(j, kLabels[c]);
  }
  j += "], \"physical_min_uv\": ";
  append_json_number(j, w.physical_min_uv());
  j += ", \"physical_max_uv\": ";
  append_json_number(j, w.physical_max_uv());
  j += ", \"step_uv\": ";
  append_json_number(j, w.step_uv());
  j += ", \"samples_clipped\": ";
  append_json_number(j, static_cast<double>(w.samples_clipped()));
  j += ", \"samples_uv\": [";
  for (Eigen::Index c = 0; c < all.rows(); ++c) {
    j += c ? ",\n[" : "\n[";
    for (Eigen::Index k = 0; k < n; ++k) {
      if (k) j += ", ";
      append_json_number(j, all(c, k));
    }
    j += "]";
  }
  j += "],\n\"annotations\": [";
  for (std::size_t i = 0; i < annotations.size(); ++i) {
    j += i ? ",\n{" : "\n{";
    j += "\"onset_s\": ";
    append_json_number(j, annotations[i].onset_s);
    j += ", \"duration_s\": ";
    append_json_number(j, annotations[i].duration_s);
    j += ", \"text\": ";
    append_json_string(j, annotations[i].text);
    j += "}";
  }
  j += "]}\n";
  std::ofstream out(dir / ("edf_" + std::to_string(fs) + ".json"), std::ios::binary);
  out << j;
  if (!out) throw std::runtime_error("cannot write the JSON sidecar");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: edf_oracle_write OUT_DIR\n");
    return 2;
  }
  try {
    for (const int fs : {200, 512}) write_case(argv[1], fs);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "edf_oracle_write: %s\n", e.what());
    return 1;
  }
  return 0;
}
