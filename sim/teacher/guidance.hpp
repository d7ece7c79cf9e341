#pragma once
// What a task tells its teacher at each step: the heading the robot should hold now, a gripper button to press
// now, and whether a round of the task just ended.

#include "firmware/io/command.hpp"

namespace leash::sim {

struct Guidance {
  float desired_heading_rad = 0.0F;
  GripperAction press = GripperAction::hold_current;  ///< hold_current: press nothing
  bool round_completed = false;
};

}  // namespace leash::sim
