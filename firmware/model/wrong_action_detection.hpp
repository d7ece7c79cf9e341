#pragma once
// Wrong-action detection D^W (the paper, Sec. II-A, Eq. 1-3). Only the winning couple i_M can be evaluated.

#include "firmware/common/angles.hpp"
#include "firmware/common/neural.hpp"

namespace leash {

/// Eq. 1: S = 1 - 2 E_r / (theta_max - theta_min), with E_r the distance on the orientation circle and the
/// span taken as 2 pi (the paper's epsilon -> 0). 1 when aligned, 0 when opposite.
inline float orientation_similarity(float desired_rad, float current_rad) {
  return 1.0F - 2.0F * circular_distance(desired_rad, current_rad) / kTwoPi;
}

struct WrongActionParameters {
  /// t_E: the winner is judged wrong only while its similarity is below 1 - t_E (0.1 = 18 degrees off).
  float error_threshold = 0.1F;
};

struct WrongActionEvaluation {
  float similarity = 0.0F;             ///< S_{i_M}(t)
  float similarity_decreasing = 0.0F;  ///< Delta S^B_{i_M}(t), Eq. 2
  float wrong = 0.0F;                  ///< D^W_{i_M}, Eq. 3
};

/// Eq. 2-3 for the winner's desired orientation, between the previous and the current heading. The previous
/// similarity is computed against the current winner's theta_d, so a change of winner between two steps is not
/// mistaken for the robot turning away.
inline WrongActionEvaluation evaluate_action(float desired_rad, float previous_heading_rad, float heading_rad,
                                             const WrongActionParameters& parameters) {
  WrongActionEvaluation evaluation;
  evaluation.similarity = orientation_similarity(desired_rad, heading_rad);
  const float previous_similarity = orientation_similarity(desired_rad, previous_heading_rad);
  evaluation.similarity_decreasing = heaviside0(previous_similarity - evaluation.similarity);
  evaluation.wrong = heaviside0(evaluation.similarity_decreasing - parameters.error_threshold - evaluation.similarity);
  return evaluation;
}

}  // namespace leash
