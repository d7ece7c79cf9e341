#pragma once
// The servo that pans the camera around the robot.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Angles are radians relative to the robot's forward axis, counter-clockwise positive; speeds are rad/s.
///
/// Status of a sample (value: PanServoState, the measured angle and whether the servo is still moving):
///   stale         no position report within the driver's timeout, or none yet since start-up
///   out_of_range  the reported angle is outside the servo's travel or not finite
///   fault         the servo reports an error (overload, overheating)
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class PanServo {
 public:
  virtual ~PanServo() = default;

  /// Turns toward angle_rad, no faster than speed_radps (> 0). Never throws: a command the driver cannot deliver
  /// is dropped and counted by the driver, and the next read() shows where the servo really is.
  virtual void command(float angle_rad, float speed_radps) noexcept = 0;

  /// The latest position. Never throws and never waits for the servo: the control loop is real-time.
  virtual Sample<PanServoState> read() noexcept = 0;
};

}  // namespace leash::hal
