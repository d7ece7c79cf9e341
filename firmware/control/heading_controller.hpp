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
  /// Past a quarter turn of error, gain * sin falls as the error grows, below the clip beyond 2.73 rad at the
  /// defaults, and is 0 at pi: an unstable equilibrium. A robot whose way on lies straight behind it (after the drop
  /// at B the way back to P is the way it came) turns there at 0.2 rad/s or less, or not at all, and a teacher takes
  /// it for a robot that will not turn. On, a robot facing more than a quarter turn away turns on the spot, and
  /// where the sin law would slow below the clip it turns at the clip, on the side of the error, or on the side of
  /// a turn already going at the clip, so that a desired orientation wobbling about pi does not flip the turn.
  /// Off: the sin law all the way round, driving on. On (the default), the reproduction corrections halved on
  /// four sets of runs; the collisions at block corners tripled on one set of rooms and fell on the others
  /// (docs/experiment-log.md, the two entries of 2026-12-25).
  bool full_rate_turn_around = true;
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

/// True when the robot faces more than a quarter turn away from theta_d: it turns on the spot
/// (HeadingControlParameters::full_rate_turn_around).
inline bool turning_around(float desired_rad, float heading_rad, const HeadingControlParameters& parameters) {
  return parameters.full_rate_turn_around && std::fabs(wrap_to_pi(desired_rad - heading_rad)) > kPi / 2.0F;
}

/// Turn rate toward theta_d. `previous_turn_radps`, the turn rate of the step before, keeps the side of a
/// turn-around under way (HeadingControlParameters::full_rate_turn_around).
inline float heading_turn_rate(float desired_rad, float heading_rad, const HeadingControlParameters& parameters,
                               float previous_turn_radps = 0.0F) {
  const float clip_radps = parameters.max_turn_rate_radps;
  const float omega = parameters.turn_gain_radps * std::sin(desired_rad - heading_rad);
  if (!turning_around(desired_rad, heading_rad, parameters) || std::fabs(omega) >= clip_radps) {
    return std::clamp(omega, -clip_radps, clip_radps);
  }
  const bool under_way = std::fabs(previous_turn_radps) >= clip_radps;
  return std::copysign(clip_radps, under_way ? previous_turn_radps : wrap_to_pi(desired_rad - heading_rad));
}

}  // namespace leash
