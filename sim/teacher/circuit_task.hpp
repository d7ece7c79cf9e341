#pragma once
// The task a scripted teacher knows: drive loops around a circle, in a direction that depends on what the
// gripper holds. The desired heading is the circle's tangent plus a pull back toward the circle, so every pose
// has a right heading and the teacher can always say which way to turn.

#include <array>

#include "firmware/model/contexts.hpp"
#include "sim/geometry/pose.hpp"
#include "sim/teacher/guidance.hpp"

namespace leash::sim {

enum class LoopDirection { counter_clockwise, clockwise };

struct CircuitTaskParameters {
  float center_x_m = 3.0F;
  float center_y_m = 3.0F;
  float radius_m = 1.5F;
  /// Pull toward the circle: the desired heading leans by atan(gain * radial error) toward it.
  float pull_gain_per_m = 1.5F;
  /// The loop direction for each gripper state (open, small object, big object).
  std::array<LoopDirection, 3> direction{LoopDirection::counter_clockwise, LoopDirection::clockwise,
                                         LoopDirection::counter_clockwise};
};

class CircuitTask {
 public:
  explicit CircuitTask(const CircuitTaskParameters& parameters = {}) : parameters_(parameters) {}

  float desired_heading_rad(const Pose2D& pose, GripperWidthClass gripper) const;
  /// The heading to hold, and round_completed once the robot has gone around the centre once more in the
  /// direction of `gripper` since the last completed round (or since restart_round()).
  Guidance update(const Pose2D& pose, GripperWidthClass gripper);
  void restart_round() { started_ = false; }
  /// Angle of the pose around the circle's centre, compass frame.
  float polar_angle_rad(const Pose2D& pose) const;
  LoopDirection direction(GripperWidthClass gripper) const {
    return parameters_.direction[static_cast<std::size_t>(gripper)];
  }
  const CircuitTaskParameters& parameters() const { return parameters_; }

 private:
  CircuitTaskParameters parameters_;
  bool started_ = false;
  float polar_rad_ = 0.0F;
  float travelled_rad_ = 0.0F;
};

}  // namespace leash::sim
