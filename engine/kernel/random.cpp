#include "engine/kernel/random.hpp"

#include "engine/kernel/hash.hpp"

#include <cmath>
#include <stdexcept>

namespace bcisim::kernel {
namespace {

// 128-bit product for Lemire's method; __extension__ keeps -Wpedantic quiet about the GCC type.
__extension__ typedef unsigned __int128 Uint128;

constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  std::uint64_t s = h ^ v;
  return splitmix64(s);
}

}  // namespace

// SplitMix64: the standard way to expand one 64-bit seed into the 256-bit xoshiro state, and a
// good 64-bit finaliser for hashing.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t hash_stream_key(const StreamKey& key) {
  // FNV-1a over the path bytes, then each integer field mixed in with a SplitMix64 finaliser.
  // Distinct domains get distinct tags so that (subject 1, trial none) != (subject none, trial 1).
  const std::uint64_t path_hash = fnv1a64(key.path);
  std::uint64_t h = mix(0x62636973696D0001ULL /* "bcisim" v1 */, key.seed);
  h = mix(h, key.subject ^ 0x5375626A65637400ULL);
  h = mix(h, key.trial ^ 0x547269616C000000ULL);
  h = mix(h, path_hash);
  return h;
}

RandomStream::RandomStream(const StreamKey& key) { seed_with(hash_stream_key(key)); }

RandomStream RandomStream::from_seed(std::uint64_t seed) {
  RandomStream r;
  r.seed_with(seed);
  return r;
}

RandomStream RandomStream::from_state(const std::array<std::uint64_t, 4>& state) {
  if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
    throw std::invalid_argument("xoshiro256** state must not be all zero");
  }
  RandomStream r;
  r.s_ = state;
  return r;
}

void RandomStream::seed_with(std::uint64_t seed) {
  std::uint64_t sm = seed;
  for (auto& w : s_) w = splitmix64(sm);
  has_spare_normal_ = false;
}

std::uint64_t RandomStream::next_u64() {
  // xoshiro256** 1.0.
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double RandomStream::uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double RandomStream::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

std::uint64_t RandomStream::uniform_index(std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("uniform_index: n must be > 0");
  // Lemire 2019, "Fast random integer generation in an interval".
  Uint128 m = static_cast<Uint128>(next_u64()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<Uint128>(next_u64()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

double RandomStream::normal(double mean, double sd) {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return mean + sd * spare_normal_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * factor;
  has_spare_normal_ = true;
  return mean + sd * (u * factor);
}

double RandomStream::exponential(double rate) {
  if (!(rate > 0.0)) throw std::invalid_argument("exponential: rate must be > 0");
  // 1 - u is in (0, 1], so the logarithm is finite.
  return -std::log1p(-uniform01()) / rate;
}

std::int64_t RandomStream::poisson(double mean) {
  if (!(mean >= 0.0) || !std::isfinite(mean)) throw std::invalid_argument("poisson: mean must be finite and >= 0");
  if (mean == 0.0) return 0;
  if (mean >= kPoissonSmallMean) return poisson_ptrs(mean);
  // Knuth: count uniforms until their product falls below e^-mean.
  const double limit = std::exp(-mean);
  std::int64_t k = 0;
  double product = uniform01();
  while (product > limit) {
    ++k;
    product *= uniform01();
  }
  return k;
}

std::int64_t RandomStream::poisson_ptrs(double mean) {
  // W. Hörmann, "The transformed rejection method for generating Poisson random variables",
  // Insurance: Mathematics and Economics 12 (1993), algorithm PTRS; valid for mean >= 10.
  const double smu = std::sqrt(mean);
  const double b = 0.931 + 2.53 * smu;
  const double a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
  const double v_r = 0.9277 - 3.6224 / (b - 2.0);
  const double log_mean = std::log(mean);
  for (;;) {
    const double u = uniform01() - 0.5;
    const double v = uniform01();
    const double us = 0.5 - std::fabs(u);
    const double k = std::floor((2.0 * a / us + b) * u + mean + 0.43);
    if (us >= 0.07 && v <= v_r) return static_cast<std::int64_t>(k);
    if (k < 0.0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <= -mean + k * log_mean - std::lgamma(k + 1.0)) {
      return static_cast<std::int64_t>(k);
    }
  }
}

}  // namespace bcisim::kernel
