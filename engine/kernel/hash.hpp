#pragma once
// FNV-1a, 64 bits (Fowler, Noll, Vo): the one string hash of the tree. The random streams hash
// their component path with it (random.cpp; part of the reproducibility contract, pinned by a
// golden-value test) and the calibration cache names its files by it (engine/run/online).
#include <cstdint>
#include <string_view>

namespace bcisim::kernel {

inline constexpr std::uint64_t kFnv1a64Offset = 0xCBF29CE484222325ULL;  // 14695981039346656037
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001B3ULL;        // 1099511628211

constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1a64Offset) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1a64Prime;
  }
  return h;
}

}  // namespace bcisim::kernel
