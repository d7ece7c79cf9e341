#include "sim/teacher/block_detour.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

BlockDetour::BlockDetour(const std::vector<Block>& blocks, const BlockDetourParameters& parameters)
    : parameters_(parameters) {
  for (const Block& block : blocks) {
    const float bounding_m = 0.5F * std::hypot(block.size_x_m, block.size_y_m);
    const float look_ahead_m = block.occasional() ? parameters.occasional_look_ahead_m : parameters.look_ahead_m;
    obstacles_.push_back({block.name, {block.x_m, block.y_m}, bounding_m + parameters.clearance_m, look_ahead_m, true});
  }
}

float BlockDetour::heading_rad(const Pose2D& pose, float desired_rad, const std::string& goal_block) const {
  const Obstacle* nearest = nullptr;
  float nearest_m = INFINITY;
  float bearing_rad = 0.0F;      // from the robot to the nearest block in the way
  float half_width_rad = 0.0F;   // the angle between that bearing and the tangent to take
  for (const Obstacle& obstacle : obstacles_) {
    if (obstacle.name == goal_block || !obstacle.present) continue;
    const float dx = obstacle.centre.x_m - pose.x_m;
    const float dy = obstacle.centre.y_m - pose.y_m;
    const float distance_m = std::hypot(dx, dy);
    if (distance_m > obstacle.look_ahead_m + obstacle.radius_m || distance_m >= nearest_m) continue;
    const float bearing = std::atan2(dy, dx);
    // In the way: inside the circle and heading into its half, or outside and heading between its tangents.
    const float off_rad = std::fabs(wrap_to_pi(desired_rad - bearing));
    const bool inside = distance_m < obstacle.radius_m;
    const float width_rad = inside ? kPi / 2.0F : std::asin(obstacle.radius_m / distance_m);
    if (off_rad >= width_rad) continue;
    nearest = &obstacle;
    nearest_m = distance_m;
    bearing_rad = bearing;
    half_width_rad = width_rad;
  }
  if (nearest == nullptr) return wrap_to_two_pi(desired_rad);
  // The tangent on the side the desired heading already leans to.
  const float side = wrap_to_pi(desired_rad - bearing_rad) >= 0.0F ? 1.0F : -1.0F;
  return wrap_to_two_pi(bearing_rad + side * half_width_rad);
}

}  // namespace leash::sim
