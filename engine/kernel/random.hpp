#pragma once
// Random streams (DESIGN.md, "Randomness and reproducibility").
//
// Every component draws from its own stream, derived by hashing (seed, subject, trial, component
// path): adding a component, or creating streams in another order, never shifts another
// component's numbers. The generator is xoshiro256** (Blackman and Vigna), seeded through
// SplitMix64. The draws (uniform, normal, exponential, Poisson) are written here on purpose:
// std::*_distribution algorithms are implementation-defined, so the same seed could give other
// numbers with another standard library.
#include <array>
#include <cstdint>
#include <string_view>

namespace bcisim::kernel {

// Identifies a stream. subject and trial are plain indices (use kNone where not applicable);
// path names the component, e.g. "eeg/background" or "subject/perception".
struct StreamKey {
  static constexpr std::uint64_t kNone = ~std::uint64_t{0};
  std::uint64_t seed = 0;
  std::uint64_t subject = kNone;
  std::uint64_t trial = kNone;
  std::string_view path;
};

// One SplitMix64 step (Steele, Lea, Flood 2014): advances state, returns the next output.
std::uint64_t splitmix64(std::uint64_t& state);

// 64-bit hash of a stream key. Stable across platforms and releases: it is part of the
// reproducibility contract (the golden-value test pins it).
std::uint64_t hash_stream_key(const StreamKey& key);

class RandomStream {
 public:
  explicit RandomStream(const StreamKey& key);
  // A stream from a raw 64-bit seed (expanded with SplitMix64).
  static RandomStream from_seed(std::uint64_t seed);
  // A stream with the given raw xoshiro256** state (not all zero); for checking the generator
  // against the reference implementation's published outputs.
  static RandomStream from_state(const std::array<std::uint64_t, 4>& state);

  std::uint64_t next_u64();
  // Uniform on [0, 1) with 53 random bits.
  double uniform01();
  // Uniform on [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer on [0, n) without modulo bias (Lemire's multiply-and-reject); n > 0.
  std::uint64_t uniform_index(std::uint64_t n);
  // Normal(mean, sd) by Marsaglia's polar method; the second value of each pair is kept for the
  // next call, so the sequence of draws depends only on the stream's history.
  double normal(double mean = 0.0, double sd = 1.0);
  // Exponential with the given rate (1/mean), by inversion: -log(1 - u) / rate.
  double exponential(double rate);
  // Poisson with the given mean: Knuth's product method below kPoissonSmallMean, Hörmann's
  // transformed rejection (PTRS, 1993) above it.
  std::int64_t poisson(double mean);
  // Bernoulli(p).
  bool bernoulli(double p) { return uniform01() < p; }

  static constexpr double kPoissonSmallMean = 10.0;

 private:
  RandomStream() = default;
  void seed_with(std::uint64_t seed);
  std::int64_t poisson_ptrs(double mean);

  std::array<std::uint64_t, 4> s_{};
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;
};

}  // namespace bcisim::kernel
