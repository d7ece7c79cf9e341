#include "sim/teacher/circuit_task.hpp"

#include <cmath>

#include "firmware/common/angles.hpp"

namespace leash::sim {

float CircuitTask::polar_angle_rad(const Pose2D& pose) const {
  return wrap_to_two_pi(std::atan2(pose.y_m - parameters_.center_y_m, pose.x_m - parameters_.center_x_m));
}

float CircuitTask::desired_heading_rad(const Pose2D& pose, GripperWidthClass gripper) const {
  const float radius_m = std::hypot(pose.x_m - parameters_.center_x_m, pose.y_m - parameters_.center_y_m);
  const float lean_rad = std::atan(parameters_.pull_gain_per_m * (radius_m - parameters_.radius_m));
  const float polar_rad = polar_angle_rad(pose);
  // Counter-clockwise, the tangent is polar + pi/2 and the centre lies further counter-clockwise; clockwise mirrors.
  if (direction(gripper) == LoopDirection::counter_clockwise) return wrap_to_two_pi(polar_rad + kPi / 2.0F + lean_rad);
  return wrap_to_two_pi(polar_rad - kPi / 2.0F - lean_rad);
}

Guidance CircuitTask::update(const Pose2D& pose, GripperWidthClass gripper) {
  Guidance guidance;
  guidance.desired_heading_rad = desired_heading_rad(pose, gripper);
  const float polar_rad = polar_angle_rad(pose);
  if (!started_) {
    started_ = true;
    travelled_rad_ = 0.0F;
  } else {
    const float sign = direction(gripper) == LoopDirection::counter_clockwise ? 1.0F : -1.0F;
    travelled_rad_ += sign * wrap_to_pi(polar_rad - polar_rad_);
  }
  polar_rad_ = polar_rad;
  if (travelled_rad_ >= kTwoPi) {
    travelled_rad_ -= kTwoPi;
    guidance.round_completed = true;
  }
  return guidance;
}

}  // namespace leash::sim
