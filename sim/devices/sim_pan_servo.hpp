#pragma once
// The camera's pan servo in the simulator: it turns toward the commanded angle at finite speed, so a pan sweep takes
// the time it takes on the robot and the camera sees the angle the servo has really reached.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/clock.hpp"
#include "hal/pan_servo.hpp"

namespace leash::sim {

struct SimPanServoParameters {
  float max_speed_radps = 6.0F;         ///< commands asking for more get this
  float travel_limit_rad = 2.9670597F;  ///< +/- 170 degrees: targets beyond are clamped to the end stop
  float settled_tolerance_rad = 0.005F; ///< "moving" while further than this from the target
};

class SimPanServo final : public hal::PanServo {
 public:
  /// The clock must outlive the servo. It starts at rest at 0 (facing forward).
  explicit SimPanServo(const hal::Clock& clock, const SimPanServoParameters& parameters = {});

  /// A speed that is not positive and finite, or an angle that is not finite, cannot be delivered: the command is
  /// dropped and counted, and the servo keeps its previous one.
  void command(float angle_rad, float speed_radps) noexcept override;
  Sample<PanServoState> read() noexcept override;

  /// Moves the servo on by dt_s; the lockstep runner calls it with every physics step.
  void step(float dt_s) noexcept;

  /// Where the servo is now, for the simulated camera.
  float angle_rad() const noexcept { return angle_rad_; }
  int dropped_commands() const noexcept { return dropped_commands_; }

 private:
  const hal::Clock& clock_;
  SimPanServoParameters parameters_;
  float angle_rad_ = 0.0F;
  float target_rad_ = 0.0F;
  float speed_radps_ = 0.0F;
  int dropped_commands_ = 0;
};

}  // namespace leash::sim
