#pragma once
// A controller small enough to fill: tests reach every capacity limit in a few steps.

#include <cstddef>

namespace leash::test {

struct SmallCapacity {
  static constexpr std::size_t place_cells = 8;
  static constexpr std::size_t landmark_prototypes = 16;
  static constexpr std::size_t contexts = 4;
  static constexpr std::size_t landmarks_per_panorama = 4;
  static constexpr std::size_t landmarks_per_place = 4;
};

}  // namespace leash::test
