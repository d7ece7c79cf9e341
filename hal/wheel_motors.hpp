#pragma once
// The two motors of the differential drive.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Wheel angles are radians, wheel speeds rad/s; a positive speed on both wheels drives the robot forward.
///
/// Status of a sample (value: WheelState, encoder position and velocity of each wheel, indexed by WheelSide):
///   stale         no encoder estimate within the driver's timeout, or none yet since start-up
///   out_of_range  a position or velocity is not finite
///   fault         a motor controller reports an error (e.g. an ODrive axis error)
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class WheelMotors {
 public:
  virtual ~WheelMotors() = default;

  /// Holds each wheel at the given speed until the next command() or stop(). Never throws: a command the driver
  /// cannot deliver is dropped and counted by the driver, and the next read() shows the real speeds.
  virtual void command(float left_radps, float right_radps) noexcept = 0;

  /// Brings both wheels to rest and keeps them there until the next command(). A call of its own rather than
  /// command(0, 0) so a driver can stop the most direct way its hardware offers, and logs tell a safety stop
  /// from a commanded standstill. Never throws.
  virtual void stop() noexcept = 0;

  /// The latest encoder estimates. Never throws and never waits for the motors: the control loop is real-time.
  virtual Sample<WheelState> read() noexcept = 0;
};

}  // namespace leash::hal
