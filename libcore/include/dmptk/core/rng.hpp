// Seeded random numbers that give the same values on every platform
// (std::normal_distribution does not): xoshiro256** seeded by SplitMix64,
// normals by the Box-Muller transform.
#pragma once

#include <cstdint>

namespace dmptk {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  // Uniform in [0, 1), 53 bits.
  double uniform();
  // Standard normal.
  double normal();

 private:
  std::uint64_t s_[4];
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace dmptk
