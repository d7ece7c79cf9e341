#pragma once
// The robot as the control loop sees it: eight devices read into one SensorSnapshot, one ControllerCommand written
// back. The onboard runtime binds it to the CAN and Linux drivers, the simulator to its physics world, unit tests
// to fakes, and the loop around it stays the same:
//
//   io.apply(controller.step(io.read_snapshot()));

#include "firmware/io/command.hpp"
#include "firmware/io/snapshot.hpp"
#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/compass.hpp"
#include "hal/gripper.hpp"
#include "hal/joystick.hpp"
#include "hal/pan_servo.hpp"
#include "hal/ultrasonic.hpp"
#include "hal/wheel_motors.hpp"

namespace leash::hal {

/// Borrows the devices; they must outlive it. Build it with designated initializers so no two devices of the
/// same interface can be swapped unnoticed: RobotIo io{.clock = clock, .compass = compass, ...}.
struct RobotIo {
  Clock& clock;
  Compass& compass;
  PanServo& pan_servo;
  Ultrasonic& ultrasonic;
  Gripper& gripper;
  WheelMotors& wheels;
  Joystick& joystick;
  Camera& camera;

  /// Reads every device once and copies each sample as it is, stamp and status included; judging them is the
  /// controller's job. The clock is read last, so on a monotonic clock no stamp is later than time_s.
  SensorSnapshot read_snapshot();

  /// Stops the wheels on a safety stop, otherwise commands their speeds; moves the gripper only for an action
  /// other than hold_current; always commands the pan servo, which keeps sweeping while the robot stands.
  void apply(const ControllerCommand& command);
};

}  // namespace leash::hal
