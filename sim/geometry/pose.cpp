#include "sim/geometry/pose.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

Pose2D integrate(const Pose2D& pose, const Motion& motion, float dt_s) {
  // Midpoint rule: the heading halfway through the step gives the chord of the arc driven.
  const float mid_heading_rad = pose.heading_rad + 0.5F * motion.turn_radps * dt_s;
  Pose2D next;
  next.x_m = pose.x_m + motion.forward_mps * dt_s * std::cos(mid_heading_rad);
  next.y_m = pose.y_m + motion.forward_mps * dt_s * std::sin(mid_heading_rad);
  next.heading_rad = wrap_to_two_pi(pose.heading_rad + motion.turn_radps * dt_s);
  return next;
}

}  // namespace leash::sim
