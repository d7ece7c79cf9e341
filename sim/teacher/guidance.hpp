#pragma once
// What a task tells its teacher at each step: the heading the robot should hold now, another heading the teacher
// is content with (one leading straight to the goal), a gripper button to press now, and whether a round of the
// task just ended.

#include <optional>

#include "firmware/io/command.hpp"

namespace leash::sim {

struct Guidance {
  float desired_heading_rad = 0.0F;
  /// Also right: the heading straight to the leg's goal (around any block in the way). The paper's teacher corrects
  /// the robot "whenever it moves in the wrong direction", and a robot heading for its goal is not.
  std::optional<float> goal_heading_rad;
  /// False: the teacher starts no correction now (one under way goes on to the desired heading).
  bool may_correct = true;
  /// The robot, driving on, would run into a block: the teacher corrects a smaller error than its threshold...
  bool into_block = false;
  /// ...and carries such a correction this far past the right heading, away from the block, so that it turns the
  /// robot beyond what the wrong-action detection (Eq. 3's t_E) can see.
  float overshoot_rad = 0.0F;
  GripperAction press = GripperAction::hold_current;  ///< hold_current: press nothing
  bool round_completed = false;
};

/// Of the headings `guidance` is content with, the one nearest to `heading_rad`: the one a teacher corrects toward.
float nearest_right_heading_rad(float heading_rad, const Guidance& guidance);

}  // namespace leash::sim
