// RobotIo: every device read once into the snapshot as it is; each command routed to its device.
#include <cstdint>
#include <utility>

#include <catch2/catch.hpp>

#include "hal/robot_io.hpp"
#include "tests/support/fake_devices.hpp"

using namespace leash;
using leash::test::FakeRobot;

namespace {

ControllerCommand driving_command() {
  ControllerCommand command;
  command.wheels = {2.5F, -1.5F};
  command.pan_servo = {0.7F, 6.0F};
  command.gripper = {GripperAction::close_small, 0.03F};
  return command;
}

}  // namespace

TEST_CASE("RobotIo: reads and commands are declared noexcept, so a driver cannot throw into the loop") {
  STATIC_REQUIRE(noexcept(std::declval<const hal::Clock&>().now_s()));
  STATIC_REQUIRE(noexcept(std::declval<hal::Compass&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::Ultrasonic&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::PanServo&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::PanServo&>().command(0.0F, 0.0F)));
  STATIC_REQUIRE(noexcept(std::declval<hal::Gripper&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::Gripper&>().command(GripperCommand{})));
  STATIC_REQUIRE(noexcept(std::declval<hal::WheelMotors&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::WheelMotors&>().command(0.0F, 0.0F)));
  STATIC_REQUIRE(noexcept(std::declval<hal::WheelMotors&>().stop()));
  STATIC_REQUIRE(noexcept(std::declval<hal::Joystick&>().read()));
  STATIC_REQUIRE(noexcept(std::declval<hal::Camera&>().read()));
}

TEST_CASE("RobotIo: the snapshot copies every sample with stamp and status untouched, time from the clock") {
  FakeRobot robot;
  robot.clock.time_s = 12.5;
  robot.compass.sample = {1.25F, 12.40, SampleStatus::ok};
  robot.pan_servo.sample = {{0.5F, true}, 12.41, SampleStatus::stale};
  robot.ultrasonic.sample = {0.8F, 12.42, SampleStatus::out_of_range};
  robot.gripper.sample = {{0.06F, true}, 12.43, SampleStatus::fault};
  robot.wheels.sample = {{{{1.0F, 2.0F}}, {{3.0F, -4.0F}}}, 12.44, SampleStatus::ok};
  JoystickState joystick;
  joystick.axes = {-0.5F, 0.25F, 0.0F, 1.0F};
  joystick.buttons = 0b101U;
  joystick.connected = true;
  robot.joystick.sample = {joystick, 12.45, SampleStatus::stale};
  const GrayImage image;
  robot.camera.expose(image, 2.1F, 12.46);

  const SensorSnapshot snapshot = robot.io().read_snapshot();

  CHECK(snapshot.time_s == 12.5);

  CHECK(snapshot.compass_heading_rad.value == 1.25F);
  CHECK(snapshot.compass_heading_rad.stamp_s == 12.40);
  CHECK(snapshot.compass_heading_rad.status == SampleStatus::ok);

  CHECK(snapshot.pan_servo.value.angle_rad == 0.5F);
  CHECK(snapshot.pan_servo.value.moving);
  CHECK(snapshot.pan_servo.stamp_s == 12.41);
  CHECK(snapshot.pan_servo.status == SampleStatus::stale);

  CHECK(snapshot.ultrasonic_range_m.value == 0.8F);
  CHECK(snapshot.ultrasonic_range_m.stamp_s == 12.42);
  CHECK(snapshot.ultrasonic_range_m.status == SampleStatus::out_of_range);

  CHECK(snapshot.gripper.value.width_m == 0.06F);
  CHECK(snapshot.gripper.value.holding);
  CHECK(snapshot.gripper.stamp_s == 12.43);
  CHECK(snapshot.gripper.status == SampleStatus::fault);

  CHECK(snapshot.wheels.value.position_rad[0] == 1.0F);
  CHECK(snapshot.wheels.value.position_rad[1] == 2.0F);
  CHECK(snapshot.wheels.value.velocity_radps[0] == 3.0F);
  CHECK(snapshot.wheels.value.velocity_radps[1] == -4.0F);
  CHECK(snapshot.wheels.stamp_s == 12.44);
  CHECK(snapshot.wheels.status == SampleStatus::ok);

  CHECK(snapshot.joystick.value.axes[0] == -0.5F);
  CHECK(snapshot.joystick.value.axes[1] == 0.25F);
  CHECK(snapshot.joystick.value.axes[2] == 0.0F);
  CHECK(snapshot.joystick.value.axes[3] == 1.0F);
  CHECK(snapshot.joystick.value.buttons == 0b101U);
  CHECK(snapshot.joystick.value.connected);
  CHECK(snapshot.joystick.stamp_s == 12.45);
  CHECK(snapshot.joystick.status == SampleStatus::stale);

  CHECK(snapshot.camera.value.image == &image);
  CHECK(snapshot.camera.value.pan_angle_rad == 2.1F);
  CHECK(snapshot.camera.stamp_s == 12.46);
  CHECK(snapshot.camera.status == SampleStatus::ok);
}

TEST_CASE("RobotIo: one snapshot reads each device exactly once") {
  FakeRobot robot;
  robot.io().read_snapshot();
  CHECK(robot.compass.read_count == 1);
  CHECK(robot.pan_servo.read_count == 1);
  CHECK(robot.ultrasonic.read_count == 1);
  CHECK(robot.gripper.read_count == 1);
  CHECK(robot.wheels.read_count == 1);
  CHECK(robot.joystick.read_count == 1);
  CHECK(robot.camera.read_count == 1);
}

TEST_CASE("RobotIo: a camera frame reaches one snapshot only") {
  FakeRobot robot;
  hal::RobotIo io = robot.io();
  const GrayImage image;
  robot.camera.expose(image, 1.05F, 0.95);
  robot.clock.time_s = 1.0;
  CHECK(io.read_snapshot().camera.value.image == &image);

  robot.clock.time_s = 1.05;
  const SensorSnapshot next = io.read_snapshot();
  CHECK(next.camera.status == SampleStatus::stale);
  CHECK(next.camera.value.image == nullptr);
  CHECK(next.camera.stamp_s == 0.95);
}

TEST_CASE("RobotIo: apply routes each command to its device with its values") {
  FakeRobot robot;
  robot.io().apply(driving_command());

  CHECK(robot.wheels.command_count == 1);
  CHECK(robot.wheels.stop_count == 0);
  CHECK(robot.wheels.last_command.left_radps == 2.5F);
  CHECK(robot.wheels.last_command.right_radps == -1.5F);

  CHECK(robot.pan_servo.command_count == 1);
  CHECK(robot.pan_servo.last_command.angle_rad == 0.7F);
  CHECK(robot.pan_servo.last_command.speed_radps == 6.0F);

  CHECK(robot.gripper.command_count == 1);
  CHECK(robot.gripper.last_command.action == GripperAction::close_small);
  CHECK(robot.gripper.last_command.width_m == 0.03F);
}

TEST_CASE("RobotIo: a safety stop stops the wheels and commands no velocity, even a non-zero one") {
  FakeRobot robot;
  ControllerCommand command = driving_command();
  command.safety_stop = SafetyStop::ultrasonic;
  command.safety_stop_status = static_cast<std::uint8_t>(SampleStatus::out_of_range);
  robot.io().apply(command);

  CHECK(robot.wheels.stop_count == 1);
  CHECK(robot.wheels.command_count == 0);
  // The rest of the robot is not the wheels' business: the sweep and the teacher's gripper buttons still act.
  CHECK(robot.pan_servo.command_count == 1);
  CHECK(robot.pan_servo.last_command.angle_rad == 0.7F);
  CHECK(robot.gripper.command_count == 1);
}

TEST_CASE("RobotIo: hold_current leaves the gripper alone") {
  FakeRobot robot;
  ControllerCommand command = driving_command();
  command.gripper = {GripperAction::hold_current, 0.0F};
  robot.io().apply(command);

  CHECK(robot.gripper.command_count == 0);
  CHECK(robot.wheels.command_count == 1);
  CHECK(robot.pan_servo.command_count == 1);
}
