#pragma once
// Low-level behaviour: turn toward the desired orientation theta_d, slow down near obstacles (the paper, Sec. III:
// "the forward speed of the robot is decreased when the robot gets closer to an obstacle so that it will not bump
// into it"; there is no obstacle avoidance).

#include <algorithm>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash {

struct HeadingControlParameters {
  float turn_gain_radps = 1.5F;       ///< omega = gain * sin(theta_d - theta_cur) (docs/design.md)
  /// Clip on |omega|. A wrong couple that wins for a moment turns the robot at most this fast, so a short one
  /// leaves it within the teacher's tolerance, and a turn between couples is a smooth arc. Slower and faster clips
  /// measured worse (docs/experiment-log.md, the eighth round: 0.4 to 1.0 rad/s).
  float max_turn_rate_radps = 0.6F;
  float cruise_speed_mps = 0.15F;     ///< forward speed with nothing ahead
  float slow_down_range_m = 0.60F;    ///< below this range the forward speed falls linearly...
  float stop_range_m = 0.20F;         ///< ...to zero at this range
};

struct Motion {
  float forward_mps = 0.0F;
  float turn_radps = 0.0F;
};

/// Forward speed for an obstacle at `range_m` ahead.
inline float obstacle_limited_speed(float range_m, const HeadingControlParameters& parameters) {
  const float span_m = parameters.slow_down_range_m - parameters.stop_range_m;
  const float fraction = span_m > 0.0F ? (range_m - parameters.stop_range_m) / span_m : 1.0F;
  return parameters.cruise_speed_mps * std::clamp(fraction, 0.0F, 1.0F);
}

/// Turn rate toward theta_d.
inline float heading_turn_rate(float desired_rad, float heading_rad, const HeadingControlParameters& parameters) {
  const float omega = parameters.turn_gain_radps * std::sin(desired_rad - heading_rad);
  return std::clamp(omega, -parameters.max_turn_rate_radps, parameters.max_turn_rate_radps);
}

}  // namespace leash
