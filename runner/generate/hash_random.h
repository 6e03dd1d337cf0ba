// Counter-based pseudo-random numbers: a value is a pure function of (seed, stream, indices),
// so textures and sensor noise do not depend on thread scheduling or evaluation order, and
// the same seed always gives the same file.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace slamperf::generate {

// SplitMix64 finaliser: a good 64-bit mix.
constexpr uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

constexpr uint64_t hash_combine(uint64_t a, uint64_t b) { return mix64(a ^ mix64(b)); }

// Cheap 32-bit integer hash (lowbias32, C. Wellons) for the texture's lattice noise.
constexpr uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Uniform in [0, 1) from the top 53 bits.
constexpr double to_unit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
constexpr float to_unit_f(uint32_t h) { return static_cast<float>(h >> 8) * 0x1.0p-24f; }

// Standard normal from a 64-bit key (Box-Muller on two derived uniforms).
inline double gaussian(uint64_t key) {
  const double u1 = 1.0 - to_unit(mix64(key));  // (0, 1]
  const double u2 = to_unit(mix64(key ^ 0x5851f42d4c957f2dull));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace slamperf::generate
