#include "eeg_synth/amplifier.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace bcisim::eeg {

namespace {

std::int64_t whole_hertz(double fs_hz) {
  if (!(fs_hz > 0.0) || !std::isfinite(fs_hz) || std::floor(fs_hz) != fs_hz || fs_hz > 1e9)
    throw std::invalid_argument("Amplifier: fs_hz must be a positive whole number of hertz, got " +
                                std::to_string(fs_hz));
  return static_cast<std::int64_t>(fs_hz);
}

}  // namespace

Amplifier::Amplifier(std::vector<std::string> channel_names, double fs_hz,
                     std::int64_t capacity_samples, AmplifierOptions options)
    : channel_names_(std::move(channel_names)),
      fs_hz_(whole_hertz(fs_hz)),
      capacity_samples_(capacity_samples),
      options_(options),
      ideal_(options.gain == 1.0 && options.lsb_uv == 0.0) {
  if (channel_names_.empty()) throw std::invalid_argument("Amplifier: no channels");
  for (std::size_t i = 0; i < channel_names_.size(); ++i) {
    if (channel_names_[i].empty()) throw std::invalid_argument("Amplifier: empty channel name");
    for (std::size_t j = 0; j < i; ++j)
      if (channel_names_[j] == channel_names_[i])
        throw std::invalid_argument("Amplifier: duplicate channel name '" + channel_names_[i] + "'");
  }
  if (capacity_samples_ <= 0)
    throw std::invalid_argument("Amplifier: capacity_samples must be > 0, got " +
                                std::to_string(capacity_samples_));
  if (!std::isfinite(options_.gain) || options_.gain <= 0.0)
    throw std::invalid_argument("Amplifier: gain must be finite and > 0");
  if (!std::isfinite(options_.lsb_uv) || options_.lsb_uv < 0.0)
    throw std::invalid_argument("Amplifier: lsb_uv must be finite and >= 0 (0 = ideal)");
  // The one allocation: zero-filled so that the unused part of a young buffer is defined.
  buffer_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(channel_names_.size()),
                                  static_cast<Eigen::Index>(capacity_samples_));
}

void Amplifier::append(const Eigen::Ref<const Eigen::MatrixXd>& block) {
  if (block.rows() != buffer_.rows())
    throw std::invalid_argument("Amplifier::append: block has " + std::to_string(block.rows()) +
                                " rows, the amplifier has " + std::to_string(buffer_.rows()) +
                                " channels");
  const std::int64_t n = block.cols();
  if (n == 0) return;
  // A block longer than the ring: only its tail can survive, so copy only that.
  const std::int64_t keep = std::min(n, capacity_samples_);
  const std::int64_t src0 = n - keep;
  const std::int64_t first = total_samples_ + src0;  // absolute index of the first kept sample
  std::int64_t pos = first % capacity_samples_;
  std::int64_t done = 0;
  const double gain = options_.gain;
  const double lsb = options_.lsb_uv;
  // At most two contiguous spans: [pos, capacity) and then [0, ...) after the wrap.
  while (done < keep) {
    const std::int64_t chunk = std::min(keep - done, capacity_samples_ - pos);
    auto dst = buffer_.middleCols(static_cast<Eigen::Index>(pos), static_cast<Eigen::Index>(chunk));
    auto src = block.middleCols(static_cast<Eigen::Index>(src0 + done),
                                static_cast<Eigen::Index>(chunk));
    // Coefficient-wise expressions assigned to a block are evaluated in place (no temporary).
    if (ideal_) {
      dst = src;
    } else if (lsb == 0.0) {
      dst = src * gain;
    } else {
      dst = src.unaryExpr([gain, lsb](double x) { return std::round(gain * x / lsb) * lsb; });
    }
    done += chunk;
    pos = 0;
  }
  total_samples_ += n;
}

std::int64_t Amplifier::oldest_sample() const {
  return std::max<std::int64_t>(0, total_samples_ - capacity_samples_);
}

bool Amplifier::available(std::int64_t end_sample, std::int64_t length) const {
  if (length <= 0)
    throw std::invalid_argument("Amplifier::window: length must be > 0, got " +
                                std::to_string(length));
  if (length > capacity_samples_)
    throw std::invalid_argument("Amplifier::window: length " + std::to_string(length) +
                                " exceeds the ring capacity " + std::to_string(capacity_samples_) +
                                " samples; such a window can never be served");
  if (end_sample - length < 0)
    throw std::invalid_argument("Amplifier::window: window [" +
                                std::to_string(end_sample - length) + ", " +
                                std::to_string(end_sample) + ") starts before sample 0");
  return end_sample <= total_samples_ && end_sample - length >= oldest_sample();
}

bool Amplifier::window(std::int64_t end_sample, std::int64_t length,
                       Eigen::Ref<Eigen::MatrixXd> out) const {
  if (out.rows() != buffer_.rows() || out.cols() != length)
    throw std::invalid_argument("Amplifier::window: out must be " + std::to_string(buffer_.rows()) +
                                " x " + std::to_string(length));
  if (!available(end_sample, length)) return false;
  std::int64_t pos = (end_sample - length) % capacity_samples_;
  std::int64_t done = 0;
  while (done < length) {
    const std::int64_t chunk = std::min(length - done, capacity_samples_ - pos);
    out.middleCols(static_cast<Eigen::Index>(done), static_cast<Eigen::Index>(chunk)) =
        buffer_.middleCols(static_cast<Eigen::Index>(pos), static_cast<Eigen::Index>(chunk));
    done += chunk;
    pos = 0;
  }
  return true;
}

bool Amplifier::window(std::int64_t end_sample, std::int64_t length, std::span<const int> channels,
                       Eigen::Ref<Eigen::MatrixXd> out) const {
  if (out.rows() != static_cast<Eigen::Index>(channels.size()) || out.cols() != length)
    throw std::invalid_argument("Amplifier::window: out must be " +
                                std::to_string(channels.size()) + " x " + std::to_string(length));
  for (const int c : channels)
    if (c < 0 || c >= buffer_.rows())
      throw std::invalid_argument("Amplifier::window: channel index " + std::to_string(c) +
                                  " out of range");
  if (!available(end_sample, length)) return false;
  std::int64_t pos = (end_sample - length) % capacity_samples_;
  const auto rows = static_cast<Eigen::Index>(channels.size());
  for (Eigen::Index j = 0; j < length; ++j) {
    for (Eigen::Index r = 0; r < rows; ++r)
      out(r, j) = buffer_(channels[static_cast<std::size_t>(r)], static_cast<Eigen::Index>(pos));
    if (++pos == capacity_samples_) pos = 0;
  }
  return true;
}

Eigen::MatrixXd Amplifier::latest(std::int64_t length) const {
  if (length > total_samples_ - oldest_sample())
    throw std::out_of_range("Amplifier::latest: " + std::to_string(length) +
                            " samples requested, " +
                            std::to_string(total_samples_ - oldest_sample()) + " held");
  Eigen::MatrixXd out(buffer_.rows(), static_cast<Eigen::Index>(length));
  window(total_samples_, length, out);
  return out;
}

int Amplifier::channel_index(std::string_view name) const {
  for (std::size_t i = 0; i < channel_names_.size(); ++i)
    if (channel_names_[i] == name) return static_cast<int>(i);
  std::string have;
  for (const auto& c : channel_names_) have += (have.empty() ? "" : ", ") + c;
  throw std::invalid_argument("Amplifier: no channel '" + std::string(name) +
                              "' (channels: " + have + ")");
}

std::vector<int> Amplifier::channel_indices(std::span<const std::string> names) const {
  std::vector<int> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(channel_index(n));
  return out;
}

}  // namespace bcisim::eeg
