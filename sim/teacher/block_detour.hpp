#pragma once
// How a teacher leads the robot around a block that stands between it and where it should go: a human teacher
// would not push a robot straight into a block and wait. Each block counts as its bounding circle widened by a
// clearance for the robot's body; a heading that would run into a circle is swung to the circle's nearer tangent,
// and a robot already inside a circle (pressed against the block) is led along it, around the block. The block
// the robot is heading for is not avoided. An occasional block (Block::presence below 1) is avoided only while it
// stands in the room, and only once the robot is near enough to sense it: the teacher shows the way around at the
// place the robot can tell the obstacle is there, as in the paper's Fig. 1.

#include <string>
#include <vector>

#include "sim/geometry/floor_point.hpp"
#include "sim/geometry/pose.hpp"
#include "sim/world/world_description.hpp"

namespace leash::sim {

struct BlockDetourParameters {
  /// Added to each block's bounding radius: the robot's radius (0.12 m) and a margin for its heading control.
  float clearance_m = 0.20F;
  /// Blocks further than this from the robot are not in the way yet.
  float look_ahead_m = 1.2F;
  /// The same for an occasional block: 0.35 m beyond its circle puts the robot's centre about 0.76 m from a 0.3 m
  /// block's, where the sonar (0.12 m ahead of the centre) reads it within the obstacle range of 0.5 m.
  float occasional_look_ahead_m = 0.35F;
};

class BlockDetour {
 public:
  BlockDetour(const std::vector<Block>& blocks, const BlockDetourParameters& parameters = {});

  /// `desired_rad`, or the heading that passes around the nearest block in the way; `goal_block` is never
  /// avoided. Compass frame, [0, 2 pi).
  float heading_rad(const Pose2D& pose, float desired_rad, const std::string& goal_block) const;
  /// Block `index` (of the blocks given at construction) stands in the room, or not; every block stands at first.
  void set_present(std::size_t index, bool present) { obstacles_[index].present = present; }

 private:
  struct Obstacle {
    std::string name;
    FloorPoint centre;
    float radius_m = 0.0F;
    float look_ahead_m = 0.0F;
    bool present = true;
  };
  std::vector<Obstacle> obstacles_;
  BlockDetourParameters parameters_;
};

}  // namespace leash::sim
