#pragma once
// A tiny pseudo-random generator with a fixed, documented algorithm (SplitMix64, Steele et al. 2014), so that a
// seed gives the same numbers with every compiler and standard library: the std:: distributions do not.

#include <cstdint>

namespace leash::sim {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t mixed = state_;
    mixed = (mixed ^ (mixed >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    mixed = (mixed ^ (mixed >> 27U)) * 0x94D049BB133111EBULL;
    return mixed ^ (mixed >> 31U);
  }

  /// An integer in [low, high], both included; `low` <= `high`. Multiply-shift of the top 32 bits rather than a
  /// modulo: integer-only, so identical everywhere, and its bias (< 2^-32 per value) does not matter here.
  int in_range(int low, int high) {
    const std::uint64_t count = static_cast<std::uint64_t>(static_cast<std::int64_t>(high) - low + 1);
    const std::uint64_t offset = ((next() >> 32U) * count) >> 32U;
    return low + static_cast<int>(offset);
  }

  /// A real in [low, high) (`high` itself only by rounding); `low` <= `high`. The top 53 bits fill a double's
  /// mantissa exactly, so the only rounding is IEEE's in the scaling, the same with every compiler.
  double uniform(double low, double high) {
    const double unit = static_cast<double>(next() >> 11U) * 0x1.0p-53;
    return low + (high - low) * unit;
  }

 private:
  std::uint64_t state_;
};

}  // namespace leash::sim
