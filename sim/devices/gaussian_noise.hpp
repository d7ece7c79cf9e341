#pragma once
// Standard normal numbers from a seed, identical with every compiler and standard library: SplitMix64 bits through
// the Box-Muller transform, written out here because the std:: distributions differ between library vendors.

#include <cstdint>

#include "sim/world/splitmix64.hpp"

namespace leash::sim {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : bits_(seed) {}

  /// The next number of mean 0 and standard deviation 1.
  double next();

 private:
  SplitMix64 bits_;
  double spare_ = 0.0;  ///< Box-Muller yields pairs: the second of each pair waits here
  bool has_spare_ = false;
};

}  // namespace leash::sim
