#pragma once
// Compile-time capacities of the controller's memory. Every learned structure is sized from one of these, so the
// controller's footprint is fixed at build time and a step never allocates. Tests instantiate smaller ones to
// reach exhaustion quickly; the robot uses DefaultCapacity.

#include <cstddef>

namespace leash {

struct DefaultCapacity {
  static constexpr std::size_t place_cells = 256;
  static constexpr std::size_t landmark_prototypes = 1024;
  static constexpr std::size_t contexts = 512;
  /// N_L: landmarks kept per panorama, and so stored per place cell.
  static constexpr std::size_t landmarks_per_panorama = 32;
};

/// The context input X = [PC^R; US; GS] (Eq. 4): one neuron per place cell, two obstacle neurons, three gripper
/// neurons.
inline constexpr std::size_t kObstacleNeurons = 2;
inline constexpr std::size_t kGripperNeurons = 3;

template <class Capacity>
inline constexpr std::size_t context_input_size = Capacity::place_cells + kObstacleNeurons + kGripperNeurons;

/// Index meaning "none": no winner, no active context, no recruitment.
inline constexpr int kNone = -1;

}  // namespace leash
