#pragma once
// In-memory hal/ devices for unit tests: each returns the sample a test sets, counts its reads and records the
// last command it received. Test doubles only; drivers live in hal/can, hal/linux and sim/.

#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "firmware/io/gray_image.hpp"
#include "firmware/io/sample.hpp"
#include "hal/camera.hpp"
#include "hal/camera_frame_latch.hpp"
#include "hal/clock.hpp"
#include "hal/compass.hpp"
#include "hal/gripper.hpp"
#include "hal/joystick.hpp"
#include "hal/pan_servo.hpp"
#include "hal/robot_io.hpp"
#include "hal/ultrasonic.hpp"
#include "hal/wheel_motors.hpp"

namespace leash::test {

class FakeClock final : public hal::Clock {
 public:
  double time_s = 0.0;

  double now_s() const noexcept override { return time_s; }
};

/// The read() half every sensor fake shares.
template <class Device, class Value>
class FakeSensor : public Device {
 public:
  Sample<Value> sample;
  int read_count = 0;

  Sample<Value> read() noexcept override {
    ++read_count;
    return sample;
  }
};

using FakeCompass = FakeSensor<hal::Compass, float>;
using FakeUltrasonic = FakeSensor<hal::Ultrasonic, float>;
using FakeJoystick = FakeSensor<hal::Joystick, JoystickState>;

class FakePanServo final : public FakeSensor<hal::PanServo, PanServoState> {
 public:
  PanServoCommand last_command;
  int command_count = 0;

  void command(float angle_rad, float speed_radps) noexcept override {
    last_command = {angle_rad, speed_radps};
    ++command_count;
  }
};

class FakeGripper final : public FakeSensor<hal::Gripper, GripperState> {
 public:
  GripperCommand last_command;
  int command_count = 0;

  void command(const GripperCommand& command) noexcept override {
    last_command = command;
    ++command_count;
  }
};

class FakeWheelMotors final : public FakeSensor<hal::WheelMotors, WheelState> {
 public:
  WheelCommand last_command;
  int command_count = 0;
  int stop_count = 0;

  void command(float left_radps, float right_radps) noexcept override {
    last_command = {left_radps, right_radps};
    ++command_count;
  }
  void stop() noexcept override { ++stop_count; }
};

/// Follows the real hand-over rule (ok once, then stale) so code under test meets what drivers do.
class FakeCamera final : public hal::Camera {
 public:
  int read_count = 0;

  /// The image is borrowed, as from a driver's buffer: keep it alive while the test uses the frame.
  void expose(const GrayImage& image, float pan_angle_rad, double stamp_s) {
    latch_.expose(image, pan_angle_rad, stamp_s);
  }

  Sample<CameraFrame> read() noexcept override {
    ++read_count;
    return latch_.take();
  }

 private:
  hal::CameraFrameLatch latch_;
};

/// All eight fakes and a RobotIo bound to them.
struct FakeRobot {
  FakeClock clock;
  FakeCompass compass;
  FakePanServo pan_servo;
  FakeUltrasonic ultrasonic;
  FakeGripper gripper;
  FakeWheelMotors wheels;
  FakeJoystick joystick;
  FakeCamera camera;

  hal::RobotIo io() {
    return {.clock = clock,
            .compass = compass,
            .pan_servo = pan_servo,
            .ultrasonic = ultrasonic,
            .gripper = gripper,
            .wheels = wheels,
            .joystick = joystick,
            .camera = camera};
  }
};

}  // namespace leash::test
