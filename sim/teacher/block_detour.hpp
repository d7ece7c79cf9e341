#pragma once
// How a teacher leads the robot around a block that stands between it and where it should go: a human teacher
// would not push a robot straight into a block and wait. Each block counts as its bounding circle widened by a
// clearance for the robot's body; a heading that would run into a circle is swung to the circle's nearer tangent,
// and a robot already inside a circle (pressed against the block) is led along it, around the block. The block
// the robot is heading for is not avoided. An occasional block (Block::presence below 1) is avoided only while it
// stands in the room, and only once the robot's sonar reads it as an obstacle: the teacher shows the way around
// where the robot can tell the obstacle is there, as in the paper's Fig. 1. Leading it away earlier asks the robot
// to turn at a place where, to its sensors, nothing tells the two kinds of rounds apart.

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
  /// An occasional block is in the way once it is this near the sonar (the nearest point of its footprint): within
  /// the controller's obstacle range (NavigatorParameters::obstacle_range_m, 0.5 m), with 0.05 m to spare for the
  /// sonar's cone, whose edge rays reach a face a little further than the nearest point.
  float occasional_sensed_range_m = 0.45F;
  /// Where the sonar sits: this far ahead of the robot's centre, on its front (RobotBody::body_radius_m).
  float sonar_ahead_m = 0.12F;
  /// The robot's body radius (RobotBody::body_radius_m) and a margin: a path whose centre passes a footprint nearer
  /// than this runs the body into it.
  float contact_m = 0.14F;
  /// How far along its heading the teacher looks for a block the robot would run into: about 3 s of driving at
  /// the cruise speed, time for a reaction and a turn.
  float contact_look_ahead_m = 0.45F;
};

class BlockDetour {
 public:
  BlockDetour(const std::vector<Block>& blocks, const BlockDetourParameters& parameters = {});

  /// `desired_rad`, or the heading that passes around the nearest block in the way; `goal_block` is never
  /// avoided. Compass frame, [0, 2 pi).
  float heading_rad(const Pose2D& pose, float desired_rad, const std::string& goal_block) const;
  /// The robot, driving straight on, would run into a block within contact_look_ahead_m (`goal_block` is never
  /// counted; an occasional block only once it is near, as for heading_rad): the sonar, which sees only ahead,
  /// misses a corner the side of the body will meet.
  bool runs_into_block(const Pose2D& pose, const std::string& goal_block) const;
  /// Block `index` (of the blocks given at construction) stands in the room, or not; every block stands at first.
  void set_present(std::size_t index, bool present) { obstacles_[index].present = present; }

 private:
  struct Obstacle {
    std::string name;
    FloorPoint centre;
    float radius_m = 0.0F;
    float look_ahead_m = 0.0F;
    float half_x_m = 0.0F;  ///< the footprint, before yaw
    float half_y_m = 0.0F;
    float yaw_rad = 0.0F;
    bool occasional = false;
    bool present = true;
  };
  /// The robot is near enough to be led around `obstacle`: within the look-ahead of its circle, or, occasional,
  /// once the sonar reads it.
  bool near(const Obstacle& obstacle, const Pose2D& pose, float distance_m) const;
  std::vector<Obstacle> obstacles_;
  BlockDetourParameters parameters_;
};

}  // namespace leash::sim
