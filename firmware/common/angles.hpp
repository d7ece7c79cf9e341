#pragma once
// Angles on the orientation circle. All angles are radians, counter-clockwise positive, measured in the compass
// frame ("north" = 0). The orientation space loops on itself (the paper, Sec. II-A), so every comparison of two
// orientations goes through these helpers.

#include <cmath>
#include <numbers>

namespace leash {

inline constexpr float kTwoPi = 2.0F * std::numbers::pi_v<float>;
inline constexpr float kPi = std::numbers::pi_v<float>;

/// Maps any finite angle into [0, 2 pi).
inline float wrap_to_two_pi(float angle_rad) {
  float wrapped = std::fmod(angle_rad, kTwoPi);
  if (wrapped < 0.0F) wrapped += kTwoPi;
  // fmod of a value just below 0 can round up to exactly 2 pi after the addition.
  return wrapped >= kTwoPi ? 0.0F : wrapped;
}

/// Maps any finite angle into [-pi, pi).
inline float wrap_to_pi(float angle_rad) { return wrap_to_two_pi(angle_rad + kPi) - kPi; }

/// Unsigned distance on the circle, in [0, pi]: the paper's E_r = min(|a - b|, 2 pi - |a - b|) with both angles
/// first wrapped into [0, 2 pi) (theta_min = 0, theta_max = 2 pi).
inline float circular_distance(float a_rad, float b_rad) {
  const float difference = std::fabs(wrap_to_two_pi(a_rad) - wrap_to_two_pi(b_rad));
  return difference < kPi ? difference : kTwoPi - difference;
}

}  // namespace leash
