#pragma once
// The "where" of a landmark: its azimuth coded on a ring of neurons (docs/design.md: 72 azimuth neurons, 5 degrees
// each). A stored azimuth responds to a current one through a Gaussian of their distance on the ring, which is
// what makes place fields smooth rather than all-or-nothing.

#include <array>
#include <cmath>
#include <cstdint>

#include "firmware/common/angles.hpp"

namespace leash {

inline constexpr int kAzimuthNeurons = 72;
inline constexpr float kAzimuthNeuronWidth_rad = kTwoPi / static_cast<float>(kAzimuthNeurons);

/// The neuron whose preferred azimuth is nearest to `azimuth_rad`.
inline std::uint8_t azimuth_neuron(float azimuth_rad) {
  const int neuron = static_cast<int>(std::lround(wrap_to_two_pi(azimuth_rad) / kAzimuthNeuronWidth_rad));
  return static_cast<std::uint8_t>(neuron % kAzimuthNeurons);
}

/// Distance between two neurons around the ring, in neurons: 0 .. kAzimuthNeurons / 2.
inline int azimuth_neuron_distance(std::uint8_t a, std::uint8_t b) {
  const int difference = a > b ? a - b : b - a;
  return difference <= kAzimuthNeurons / 2 ? difference : kAzimuthNeurons - difference;
}

/// exp(-d^2 / (2 sigma^2)) for every ring distance d, tabulated once.
class AzimuthTuning {
 public:
  explicit AzimuthTuning(float sigma_neurons) {
    for (int d = 0; d <= kAzimuthNeurons / 2; ++d) {
      const float distance = static_cast<float>(d);
      response_[static_cast<std::size_t>(d)] = std::exp(-distance * distance / (2.0F * sigma_neurons * sigma_neurons));
    }
  }
  float response(std::uint8_t stored, std::uint8_t current) const {
    return response_[static_cast<std::size_t>(azimuth_neuron_distance(stored, current))];
  }

 private:
  std::array<float, kAzimuthNeurons / 2 + 1> response_{};
};

}  // namespace leash
