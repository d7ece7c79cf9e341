#pragma once
// A bench for the whole Controller without a world: it answers each command with the snapshot a compliant robot
// would give (the pan servo settles where it was told, the wheels turn as commanded and the compass reads the
// heading they give, without noise), shows the camera a
// different textured scene per pan angle and per "place", and lets a test drive the joystick.

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "firmware/common/angles.hpp"
#include "firmware/control/controller.hpp"
#include "tests/support/synthetic_images.hpp"

namespace leash::test {

class ControllerRig {
 public:
  static constexpr int kPlaces = 4;
  static constexpr int kViews = 12;  ///< textured scenes per place, one per pan-angle slot

  explicit ControllerRig(const DriveGeometry& drive = {}) : drive_(drive) {
    for (int place = 0; place < kPlaces; ++place) {
      for (int view = 0; view < kViews; ++view) {
        scenes_[static_cast<std::size_t>(place * kViews + view)] =
            random_rectangles_image(static_cast<std::uint32_t>(1 + place * kViews + view), 14);
      }
    }
  }

  /// The snapshot after `command` was applied for one period. `place` picks the scenes; `turn_axis` is the
  /// joystick.
  SensorSnapshot respond(const ControllerCommand& command, int place, float turn_axis) {
    const float turn_radps =
        (command.wheels.right_radps - command.wheels.left_radps) * drive_.wheel_radius_m / drive_.track_width_m;
    heading_rad_ = wrap_to_two_pi(heading_rad_ + turn_radps * dt_s);
    time_s_ += dt_s;

    SensorSnapshot snapshot;
    snapshot.time_s = time_s_;
    snapshot.compass_heading_rad = {heading_rad_, time_s_, SampleStatus::ok};
    snapshot.pan_servo = {{command.pan_servo.angle_rad, false}, time_s_, SampleStatus::ok};
    snapshot.ultrasonic_range_m = {range_m, time_s_, SampleStatus::ok};
    snapshot.gripper = {{gripper_width_m, false}, time_s_, SampleStatus::ok};
    WheelState wheels;
    wheels.velocity_radps = {command.wheels.left_radps, command.wheels.right_radps};
    snapshot.wheels = {wheels, time_s_, SampleStatus::ok};
    JoystickState joystick;
    joystick.connected = true;
    joystick.axes[JoystickState::kTurnAxis] = turn_axis;
    joystick.buttons = buttons;
    snapshot.joystick = {joystick, time_s_, SampleStatus::ok};
    const int view = static_cast<int>(std::lround(wrap_to_two_pi(command.pan_servo.angle_rad) / 0.5236F)) % kViews;
    snapshot.camera = {{scenes_[static_cast<std::size_t>(place * kViews + view)].get(), command.pan_servo.angle_rad},
                       time_s_, SampleStatus::ok};
    return snapshot;
  }

  double time_s() const { return time_s_; }
  float heading_rad() const { return heading_rad_; }

  static constexpr float dt_s = 0.05F;
  float range_m = 2.0F;
  float gripper_width_m = 0.10F;
  std::uint32_t buttons = 0;

 private:
  DriveGeometry drive_;
  std::array<std::unique_ptr<GrayImage>, static_cast<std::size_t>(kPlaces * kViews)> scenes_;
  double time_s_ = 0.0;
  float heading_rad_ = 0.0F;
};

}  // namespace leash::test
