#pragma once
// Ground-truth pose of the robot in a world: known to worlds and teachers, never to the controller.

#include "firmware/control/heading_controller.hpp"

namespace leash::sim {

struct Pose2D {
  float x_m = 0.0F;
  float y_m = 0.0F;
  float heading_rad = 0.0F;  ///< compass frame: 0 along +x, counter-clockwise positive
};

/// Moves a pose kinematically by a body motion for dt_s (no physics: the scripted scenarios' robot).
Pose2D integrate(const Pose2D& pose, const Motion& motion, float dt_s);

}  // namespace leash::sim
