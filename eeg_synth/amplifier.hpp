#pragma once
// The simulated amplifier: a ring buffer of the most recent samples, in microvolts, that the
// decoders read as windows (DESIGN.md, "EEG model": "Output: an amplifier ring buffer in
// microvolts").
//
// Block format (shared with the generator): an Eigen::MatrixXd, column-major, of shape
// (channels x samples) in microvolts; column j is sample j with its channels contiguous. The
// ring buffer uses the same layout, so appending a block and reading a window are at most two
// contiguous memory copies each (one when the range does not cross the wrap point).
//
// Sample index k (0-based, counted over the amplifier's whole life) is at
// kernel::sample_time(k, fs): the amplifier's clock is an integer count of samples, never
// accumulated floating-point time (DESIGN.md, "The kernel").
//
// Hot path: append() and window() never allocate and make no virtual call; the storage is
// allocated once in the constructor. (Passing an Eigen expression that is not a plain
// column-major matrix or block to append() makes Eigen::Ref build a temporary at the CALL SITE;
// pass a MatrixXd or a block of one, e.g. m.middleCols(a, n) or m.leftCols(n).)
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "engine/kernel/time.hpp"

namespace bcisim::eeg {

// Optional model of the acquisition chain, applied to every sample on append (in this order):
//   stored_uv = round_to_lsb(gain * input_uv)
// gain:   a dimensionless amplifier gain error (1 = ideal), e.g. 0.98 for a 2 % low channel.
// lsb_uv: the ADC resolution referred to the input in microvolts; 0 means ideal (no
//         quantisation). Research amplifiers resolve 0.01-0.5 uV (e.g. 24-bit converters with a
//         few hundred mV of input range), far below the EEG's tens of microvolts, which is why
//         the default is ideal. Rounding is to the nearest multiple, ties away from zero
//         (std::round), which is deterministic on every platform.
struct AmplifierOptions {
  double gain = 1.0;
  double lsb_uv = 0.0;
};

class Amplifier {
 public:
  // channel_names: unique, non-empty; fs_hz: positive and a whole number of hertz (the kernel's
  // sample clock is k * 1e9 / fs in integers); capacity_samples: how many of the most recent
  // samples are kept per channel (> 0). Throws std::invalid_argument otherwise.
  Amplifier(std::vector<std::string> channel_names, double fs_hz, std::int64_t capacity_samples,
            AmplifierOptions options = {});

  // Appends a block (channels x n, microvolts; n may be 0 or exceed the capacity, in which case
  // only its last capacity_samples samples are kept). Throws std::invalid_argument if the block
  // does not have one row per channel. No allocation.
  void append(const Eigen::Ref<const Eigen::MatrixXd>& block);

  // Copies samples [end_sample - length, end_sample) of every channel into out
  // (channels x length). Returns false, and leaves out untouched, when any of those samples is
  // not yet appended (end_sample > total_samples()) or no longer held (end_sample - length <
  // oldest_sample()): both are ordinary situations for a decoder polling on a schedule, so they
  // are reported, not thrown. Throws std::invalid_argument for requests that can never succeed
  // or are malformed: length <= 0, length > capacity_samples(), a negative start, or out of the
  // wrong shape. No allocation.
  bool window(std::int64_t end_sample, std::int64_t length, Eigen::Ref<Eigen::MatrixXd> out) const;
  // The same for a subset of channels (indices from channel_indices(); out has one row per
  // index, in the order given). Used by decoders that read only a few channels (O1/O2, C3/C4).
  bool window(std::int64_t end_sample, std::int64_t length, std::span<const int> channels,
              Eigen::Ref<Eigen::MatrixXd> out) const;

  // The most recent `length` samples (channels x length). Convenience for tests and tools: it
  // allocates the result. Throws std::out_of_range if fewer than `length` samples are held.
  Eigen::MatrixXd latest(std::int64_t length) const;

  // Row index of a channel by its exact name; throws std::invalid_argument naming the channel
  // and listing the available ones if absent.
  int channel_index(std::string_view name) const;
  std::vector<int> channel_indices(std::span<const std::string> names) const;

  std::int64_t total_samples() const { return total_samples_; }  // ever appended
  // Index of the oldest sample still held: max(0, total_samples() - capacity_samples()).
  std::int64_t oldest_sample() const;
  std::int64_t capacity_samples() const { return capacity_samples_; }
  int channel_count() const { return static_cast<int>(channel_names_.size()); }
  const std::vector<std::string>& channel_names() const { return channel_names_; }
  double fs_hz() const { return static_cast<double>(fs_hz_); }
  const AmplifierOptions& options() const { return options_; }
  // Time of sample k: kernel::sample_time(k, fs).
  kernel::Time sample_time(std::int64_t k) const { return kernel::sample_time(k, fs_hz_); }

 private:
  // Validates a request shared by both window() overloads; returns false when not available.
  bool available(std::int64_t end_sample, std::int64_t length) const;

  std::vector<std::string> channel_names_;
  std::int64_t fs_hz_;
  std::int64_t capacity_samples_;
  AmplifierOptions options_;
  bool ideal_;                 // gain 1 and no quantisation: append is a plain copy
  Eigen::MatrixXd buffer_;     // channels x capacity; sample k lives in column k % capacity
  std::int64_t total_samples_ = 0;
};

}  // namespace bcisim::eeg
