#pragma once
// Everything the controller learns of the world in one step. The controller reads no clock and no device:
// this struct is its whole input.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash {

struct SensorSnapshot {
  double time_s = 0.0;  ///< now, on the clock every sample's stamp_s uses

  Sample<float> compass_heading_rad;  ///< robot heading in the compass frame, counter-clockwise positive
  Sample<PanServoState> pan_servo;
  Sample<float> ultrasonic_range_m;   ///< distance to the nearest echo ahead
  Sample<GripperState> gripper;
  Sample<WheelState> wheels;
  Sample<JoystickState> joystick;
  /// stale when no new image arrived since the previous step; ok with a new frame otherwise
  Sample<CameraFrame> camera;
};

}  // namespace leash
