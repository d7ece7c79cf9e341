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
  /// Landmarks of one pan sweep the place cells are recognised on: every image's strongest points
  /// (K = 6 images x VisionParameters::max_points_per_image = 16).
  static constexpr std::size_t landmarks_per_panorama = 144;
  /// N_L: the most salient landmarks of its panorama a place cell stores. Recognising on more landmarks than are
  /// stored keeps a place recognised when image noise or a slight turn reorders the saliencies and a stored
  /// landmark drops out of the panorama's N_L strongest.
  static constexpr std::size_t landmarks_per_place = 48;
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
