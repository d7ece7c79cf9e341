#pragma once
// The two wheel motors on the physics body: commands set the body's wheel speed set points, encoders report the
// body's integrated wheel angles and actual speeds, each wheel's times a fixed scale drawn from the seed.
//
// The body moves by the nominal wheel radius and track (RobotBody), the controller computes odometry with the same
// nominal ones, so without the scales the odometry would be exact, which no real robot's is. A real wheel's
// effective radius differs from the drawing's by a percent or so, and the track's effective width (where the
// tyres really grip) by some more; whichever it is, odometry sees it as the encoders reading each wheel's turn a
// few percent off. Slip comes for free: a robot held by a wall keeps turning its wheels (RobotBody).

#include <array>
#include <cstdint>

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/wheel_motors.hpp"
#include "sim/physics/robot_body.hpp"

namespace leash::sim {

struct SimWheelMotorsParameters {
  /// Standard deviation of each wheel's encoder scale around 1, drawn once per seed: 2 % makes the odometry's yaw
  /// drift about 0.8 degree/s at 0.1 m/s and turn a few percent more or less than the robot does.
  float odometry_scale_sigma = 0.02F;
};

class SimWheelMotors final : public hal::WheelMotors {
 public:
  /// Body and clock must outlive the motors. The encoders' scales come from `seed` alone.
  SimWheelMotors(RobotBody& body, const hal::Clock& clock, std::uint64_t seed,
                 const SimWheelMotorsParameters& parameters = {});

  /// What each encoder reads per radian the wheel turns, indexed by WheelSide.
  const std::array<float, 2>& encoder_scales() const noexcept { return encoder_scales_; }

  /// A speed that is not finite cannot be delivered: the command is dropped and counted, the wheels keep theirs.
  void command(float left_radps, float right_radps) noexcept override;
  void stop() noexcept override;
  Sample<WheelState> read() noexcept override;

  int dropped_commands() const noexcept { return dropped_commands_; }
  int stops() const noexcept { return stops_; }

 private:
  RobotBody& body_;
  const hal::Clock& clock_;
  std::array<float, 2> encoder_scales_{};
  int dropped_commands_ = 0;
  int stops_ = 0;
};

}  // namespace leash::sim
