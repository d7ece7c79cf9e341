#pragma once
// Rate-limited motion of a simulated actuator (pan servo, gripper jaws) toward its set point.

#include <cmath>

namespace leash::sim {

/// `current` moved toward `target` by at most max_step (>= 0); the last step lands on the target exactly, so an
/// actuator that has arrived compares equal to its set point.
inline float move_toward(float current, float target, float max_step) {
  const float remaining = target - current;
  return std::fabs(remaining) <= max_step ? target : current + std::copysign(max_step, remaining);
}

}  // namespace leash::sim
