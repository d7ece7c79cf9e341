#pragma once
// What the controller asks of the actuators after one step, and why it may have refused to move.

#include <cstdint>

namespace leash {

struct PanServoCommand {
  float angle_rad = 0.0F;
  float speed_radps = 0.0F;
};

enum class GripperAction : std::uint8_t { hold_current, open, close_small, close_big };

struct GripperCommand {
  GripperAction action = GripperAction::hold_current;
  float width_m = 0.0F;  ///< target opening for the action (unused for hold_current)
};

struct WheelCommand {
  float left_radps = 0.0F;
  float right_radps = 0.0F;
};

/// Which required input stopped the robot.
enum class SafetyStop : std::uint8_t {
  none,
  compass,
  ultrasonic,
  wheels,
  pan_servo,
  camera,
};

const char* to_string(SafetyStop stop);

struct ControllerCommand {
  WheelCommand wheels;
  PanServoCommand pan_servo;
  GripperCommand gripper;
  SafetyStop safety_stop = SafetyStop::none;  ///< wheels are zero whenever this is not none
  std::uint8_t safety_stop_status = 0;        ///< the SampleStatus of the input that caused the stop
  /// The range sensor reads too close to measure: no forward motion, turning allowed (safety_monitor.hpp).
  bool blocked_ahead = false;
};

}  // namespace leash
