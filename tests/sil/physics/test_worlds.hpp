#pragma once
// Worlds built in code for the physics tests, and the ground-truth geometry to judge the robot in them.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/geometry/pose.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim::test {

inline Block square_block(std::string name, float x_m, float y_m, float size_m, float yaw_rad = 0.0F) {
  Block block;
  block.name = std::move(name);
  block.x_m = x_m;
  block.y_m = y_m;
  block.size_x_m = size_m;
  block.size_y_m = size_m;
  block.yaw_rad = yaw_rad;
  return block;
}

inline WorldDescription room(float width_m, float depth_m, RobotStart start, std::vector<Block> blocks = {}) {
  WorldDescription world;
  world.room_width_m = width_m;
  world.room_depth_m = depth_m;
  world.start = start;
  world.blocks = std::move(blocks);
  return world;
}

/// Like the paper's Fig. 4: a 6 m x 6 m room with the white pick-up block P and the drop blocks A (red) and B (blue).
inline WorldDescription fig4_like_room() {
  WorldDescription world = room(6.0F, 6.0F, {3.0F, 1.0F, 1.5707964F},
                                {square_block("P", 3.0F, 5.0F, 0.4F), square_block("A", 1.0F, 2.5F, 0.4F),
                                 square_block("B", 5.0F, 2.5F, 0.4F)});
  world.blocks[1].colour = {220, 40, 40};
  world.blocks[2].colour = {40, 60, 220};
  return world;
}

/// Distance from the robot's axis to the nearest wall face or block side; 0 inside a block or outside the room.
inline float clearance_m(const WorldDescription& world, const Pose2D& pose) {
  float nearest_m = std::min({pose.x_m, world.room_width_m - pose.x_m, pose.y_m, world.room_depth_m - pose.y_m});
  for (const Block& block : world.blocks) {
    // Into the block's frame, where its footprint is an axis-aligned rectangle.
    const float dx_m = pose.x_m - block.x_m;
    const float dy_m = pose.y_m - block.y_m;
    const float c = std::cos(block.yaw_rad);
    const float s = std::sin(block.yaw_rad);
    const float outside_x_m = std::max(std::fabs(c * dx_m + s * dy_m) - block.size_x_m / 2.0F, 0.0F);
    const float outside_y_m = std::max(std::fabs(-s * dx_m + c * dy_m) - block.size_y_m / 2.0F, 0.0F);
    nearest_m = std::min(nearest_m, std::hypot(outside_x_m, outside_y_m));
  }
  return std::max(nearest_m, 0.0F);
}

}  // namespace leash::sim::test
