#pragma once
// The two wheel motors on the physics body: commands set the body's wheel speed set points, encoders report the
// body's integrated wheel angles and actual speeds.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/wheel_motors.hpp"
#include "sim/physics/robot_body.hpp"

namespace leash::sim {

class SimWheelMotors final : public hal::WheelMotors {
 public:
  /// Body and clock must outlive the motors.
  SimWheelMotors(RobotBody& body, const hal::Clock& clock) : body_(body), clock_(clock) {}

  /// A speed that is not finite cannot be delivered: the command is dropped and counted, the wheels keep theirs.
  void command(float left_radps, float right_radps) noexcept override;
  void stop() noexcept override;
  Sample<WheelState> read() noexcept override;

  int dropped_commands() const noexcept { return dropped_commands_; }
  int stops() const noexcept { return stops_; }

 private:
  RobotBody& body_;
  const hal::Clock& clock_;
  int dropped_commands_ = 0;
  int stops_ = 0;
};

}  // namespace leash::sim
