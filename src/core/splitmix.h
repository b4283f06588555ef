#pragma once
// SplitMix64 (Steele, Lea & Flood 2014): a cheap, well-mixed 64-bit hash, for counter-based
// random numbers that do not depend on thread order.
#include <cstdint>

namespace pneuma {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace pneuma
