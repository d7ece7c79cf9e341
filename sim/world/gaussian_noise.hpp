#pragma once
// Standard normal numbers from a seed, identical with every compiler and standard library: SplitMix64 bits through
// the Box-Muller transform, written out here because the std:: distributions differ between library vendors.

#include <cmath>
#include <cstdint>
#include <numbers>

#include "sim/world/splitmix64.hpp"

namespace leash::sim {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : bits_(seed) {}

  /// The next number of mean 0 and standard deviation 1.
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1] keeps the logarithm finite; u2 in [0, 1) covers the circle once. The top 53 bits fill a
    // double's mantissa exactly.
    constexpr double kUnitPerBit = 0x1.0p-53;
    const double u1 = static_cast<double>((bits_.next() >> 11U) + 1U) * kUnitPerBit;
    const double u2 = static_cast<double>(bits_.next() >> 11U) * kUnitPerBit;
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  SplitMix64 bits_;
  double spare_ = 0.0;  ///< Box-Muller yields pairs: the second of each pair waits here
  bool has_spare_ = false;
};

}  // namespace leash::sim
