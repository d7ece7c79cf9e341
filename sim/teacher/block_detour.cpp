#include "sim/teacher/block_detour.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

namespace {

/// Distance from `point` to the rectangle of half extents `half_x_m` x `half_y_m` centred on `centre` and turned
/// by `yaw_rad`; 0 inside.
float distance_to_footprint_m(FloorPoint point, FloorPoint centre, float half_x_m, float half_y_m, float yaw_rad) {
  const float dx = point.x_m - centre.x_m;
  const float dy = point.y_m - centre.y_m;
  const float c = std::cos(yaw_rad);
  const float s = std::sin(yaw_rad);
  const float along_x_m = std::fabs(c * dx + s * dy) - half_x_m;
  const float along_y_m = std::fabs(-s * dx + c * dy) - half_y_m;
  return std::hypot(std::max(along_x_m, 0.0F), std::max(along_y_m, 0.0F));
}

}  // namespace

BlockDetour::BlockDetour(const std::vector<Block>& blocks, const BlockDetourParameters& parameters)
    : parameters_(parameters) {
  for (const Block& block : blocks) {
    const float bounding_m = 0.5F * std::hypot(block.size_x_m, block.size_y_m);
    obstacles_.push_back({block.name, {block.x_m, block.y_m}, bounding_m + parameters.clearance_m,
                          parameters.look_ahead_m, 0.5F * block.size_x_m, 0.5F * block.size_y_m, block.yaw_rad,
                          block.occasional(), true});
  }
}

bool BlockDetour::near(const Obstacle& obstacle, const Pose2D& pose, float distance_m) const {
  if (!obstacle.occasional) return distance_m <= obstacle.look_ahead_m + obstacle.radius_m;
  const FloorPoint sonar{pose.x_m + parameters_.sonar_ahead_m * std::cos(pose.heading_rad),
                         pose.y_m + parameters_.sonar_ahead_m * std::sin(pose.heading_rad)};
  return distance_to_footprint_m(sonar, obstacle.centre, obstacle.half_x_m, obstacle.half_y_m, obstacle.yaw_rad) <=
         parameters_.occasional_sensed_range_m;
}

bool BlockDetour::runs_into_block(const Pose2D& pose, const std::string& goal_block) const {
  constexpr float kStep_m = 0.02F;
  const float cos_heading = std::cos(pose.heading_rad);
  const float sin_heading = std::sin(pose.heading_rad);
  for (const Obstacle& obstacle : obstacles_) {
    if (obstacle.name == goal_block || !obstacle.present) continue;
    const float distance_m = std::hypot(obstacle.centre.x_m - pose.x_m, obstacle.centre.y_m - pose.y_m);
    if (distance_m > obstacle.radius_m + parameters_.contact_look_ahead_m || !near(obstacle, pose, distance_m)) {
      continue;
    }
    for (float along_m = 0.0F; along_m <= parameters_.contact_look_ahead_m; along_m += kStep_m) {
      const FloorPoint centre{pose.x_m + along_m * cos_heading, pose.y_m + along_m * sin_heading};
      if (distance_to_footprint_m(centre, obstacle.centre, obstacle.half_x_m, obstacle.half_y_m, obstacle.yaw_rad) <
          parameters_.contact_m) {
        return true;
      }
    }
  }
  return false;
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
    if (distance_m >= nearest_m || !near(obstacle, pose, distance_m)) continue;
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
