// The runtime's control step on fake devices (host/runtime/control_cycle.hpp): the firmware's safety verdict is the
// only judge of the sensors. An ultrasonic too close to measure is "blocked ahead": the robot turns on the
// teacher's joystick, never drives forward and is not stopped; a stale ultrasonic still stops it.
#include <catch2/catch.hpp>

#include <memory>

#include "firmware/control/drive_kinematics.hpp"
#include "firmware/control/teaching.hpp"
#include "host/runtime/control_cycle.hpp"
#include "tests/support/fake_devices.hpp"
#include "tests/support/synthetic_images.hpp"

using namespace leash;
using namespace leash::runtime;

namespace {

constexpr double kPeriod_s = 0.05;
constexpr double kFramePeriod_s = 1.0 / 15.0;
constexpr float kFullLeft = 1.0F;  ///< the turn axis pushed all the way: counter-clockwise

/// A teaching session on fake devices, every sample fresh at each step but the ultrasonic's status, which the test
/// sets; the teacher holds the turn axis at kFullLeft.
class CycleRig {
 public:
  explicit CycleRig(SampleStatus ultrasonic_status) : ultrasonic_status_(ultrasonic_status) {
    config_.control.teaching = true;
    controller_ = std::make_unique<RuntimeController>(config_.controller);
    cycle_ = std::make_unique<ControlCycle>(config_);
    robot_.joystick.sample.value.connected = true;
    robot_.joystick.sample.value.axes[JoystickState::kTurnAxis] = kFullLeft;
    robot_.gripper.sample.value.width_m = config_.controller.gripper.open_width_m;
  }

  CycleOutput step() {
    const double now_s = robot_.clock.time_s;
    robot_.compass.sample = {1.0F, now_s, SampleStatus::ok};
    // Too close to measure, the driver keeps the last value (hal/ultrasonic.hpp): a reading of 0.05 m.
    robot_.ultrasonic.sample = {0.05F, now_s, ultrasonic_status_};
    robot_.pan_servo.sample = {robot_.pan_servo.sample.value, now_s, SampleStatus::ok};
    robot_.gripper.sample = {robot_.gripper.sample.value, now_s, SampleStatus::ok};
    robot_.wheels.sample = {robot_.wheels.sample.value, now_s, SampleStatus::ok};
    robot_.joystick.sample = {robot_.joystick.sample.value, now_s, SampleStatus::ok};
    if (now_s >= next_frame_s_) {
      robot_.camera.expose(*image_, robot_.pan_servo.sample.value.angle_rad, now_s);
      next_frame_s_ += kFramePeriod_s;
    }
    hal::RobotIo io = robot_.io();
    const CycleOutput out = cycle_->run(*controller_, io, CycleInput{.last_step_s = now_s - kPeriod_s});
    robot_.clock.time_s += kPeriod_s;
    return out;
  }

  const RuntimeConfig& config() const { return config_; }
  const test::FakeWheelMotors& wheels() const { return robot_.wheels; }

 private:
  SampleStatus ultrasonic_status_;
  RuntimeConfig config_;
  std::unique_ptr<RuntimeController> controller_;
  std::unique_ptr<ControlCycle> cycle_;
  test::FakeRobot robot_;
  std::unique_ptr<GrayImage> image_ = test::uniform_image(128);
  double next_frame_s_ = 0.0;
};

}  // namespace

TEST_CASE("An ultrasonic too close to measure turns on the joystick, never drives forward, and is not stopped") {
  CycleRig rig(SampleStatus::out_of_range);
  const ControllerParameters& parameters = rig.config().controller;
  // A pure turn at the teacher's full rate: the wheels opposite, at the speed the drive geometry gives.
  const float turn_radps = teacher_turn(kFullLeft, parameters.teaching).turn_radps;
  const WheelCommand expected = wheel_command(Motion{.forward_mps = 0.0F, .turn_radps = turn_radps}, parameters.drive);
  REQUIRE(expected.right_radps > 0.0F);
  REQUIRE(expected.left_radps == Approx(-expected.right_radps));

  // The supervisor starts held and drives after recover_after_s (0.5 s) of good conditions; then 4.5 s more.
  int driving_steps = 0;
  for (int k = 0; k < 100; ++k) {
    const CycleOutput out = rig.step();
    CHECK(out.command.safety_stop == SafetyStop::none);
    CHECK(out.command.blocked_ahead);
    CHECK(out.supervisor.state != SupervisorState::sensor_stop);
    CHECK(out.command.wheels.left_radps + out.command.wheels.right_radps == Approx(0.0F).margin(1e-6));
    if (k >= 11) {
      REQUIRE(out.supervisor.state == SupervisorState::running);
      REQUIRE(out.supervisor.motors == MotorAction::drive);
      CHECK(rig.wheels().last_command.left_radps == Approx(expected.left_radps));
      CHECK(rig.wheels().last_command.right_radps == Approx(expected.right_radps));
      ++driving_steps;
    }
  }
  CHECK(driving_steps == 89);
  CHECK(rig.wheels().stop_count == 0);
}

TEST_CASE("A stale ultrasonic stops the robot: the controller's verdict is a sensor stop") {
  CycleRig rig(SampleStatus::stale);
  for (int k = 0; k < 40; ++k) {
    const CycleOutput out = rig.step();
    CHECK(out.command.safety_stop == SafetyStop::ultrasonic);
    CHECK(out.supervisor.state == SupervisorState::sensor_stop);
    CHECK(out.supervisor.motors == MotorAction::hold_zero);
  }
  CHECK(rig.wheels().command_count == 0);
  CHECK(rig.wheels().stop_count == 40);
}
