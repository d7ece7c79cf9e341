#pragma once
// Local views of uniform noise, for the tests and the benchmark that need many distinct views.

#include <cstdint>

#include "firmware/vision/local_view.hpp"

namespace leash::test {

/// Values uniform in [0, 1) from a linear congruential generator: two such views differ by ~1/3 on average, far
/// below the recruitment vigilance, so each distinct view becomes its own prototype.
inline LocalView synthetic_view(std::uint32_t seed) {
  LocalView view;
  std::uint32_t state = seed * 2654435761U + 1U;
  for (float& value : view.values) {
    state = state * 1664525U + 1013904223U;
    value = static_cast<float>(state >> 8U) / 16777216.0F;
  }
  return view;
}

}  // namespace leash::test
