#pragma once
// Differential drive: body motion to wheel angular velocities.

#include <algorithm>
#include <cmath>

#include "firmware/control/heading_controller.hpp"
#include "firmware/io/command.hpp"

namespace leash {

struct DriveGeometry {
  float wheel_radius_m = 0.035F;
  float track_width_m = 0.20F;           ///< distance between the wheels' contact points
  float max_wheel_speed_radps = 12.0F;   ///< both wheels are scaled down together so the turn is kept
};

inline WheelCommand wheel_command(const Motion& motion, const DriveGeometry& geometry) {
  const float half_track_m = geometry.track_width_m / 2.0F;
  float left = (motion.forward_mps - motion.turn_radps * half_track_m) / geometry.wheel_radius_m;
  float right = (motion.forward_mps + motion.turn_radps * half_track_m) / geometry.wheel_radius_m;
  const float largest = std::max(std::fabs(left), std::fabs(right));
  if (largest > geometry.max_wheel_speed_radps) {
    const float scale = geometry.max_wheel_speed_radps / largest;
    left *= scale;
    right *= scale;
  }
  return {left, right};
}

}  // namespace leash
