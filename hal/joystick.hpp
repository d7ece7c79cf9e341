#pragma once
// The teacher's joystick: turn corrections and the gripper buttons.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"

namespace leash::hal {

/// Axes are unitless in [-1, 1] (JoystickState::kTurnAxis positive turns the robot counter-clockwise); buttons
/// are bits. A pad known to be unplugged reads ok with connected = false: the teacher letting go is no error.
///
/// Status of a sample (value: JoystickState):
///   stale         no report within the driver's timeout, or none yet since start-up
///   out_of_range  an axis outside [-1, 1] or not finite
///   fault         the device or its link reports an error
/// A sample that is not ok keeps the last value and its stamp, so its age stays known.
class Joystick {
 public:
  virtual ~Joystick() = default;

  /// The latest axes and buttons. Never throws and never waits for the device: the control loop is real-time.
  virtual Sample<JoystickState> read() noexcept = 0;
};

}  // namespace leash::hal
