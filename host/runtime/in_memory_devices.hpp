#pragma once
// Devices without hardware, for the runtime's tests and the jitter benchmark: every sensor answers ok, stamped
// now; the pan servo is where it was last commanded; the wheels report the speeds last commanded (zero after a
// stop) and remember whether they were stopped and idled, so a test can see the shutdown order in the report. The
// robot does not move: the compass and the range stay constant.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/compass.hpp"
#include "hal/gripper.hpp"
#include "hal/joystick.hpp"
#include "hal/pan_servo.hpp"
#include "hal/ultrasonic.hpp"
#include "hal/wheel_motors.hpp"
#include "host/runtime/device_readings.hpp"
#include "host/runtime/robot_devices.hpp"
#include "host/runtime/runtime_camera.hpp"
#include "host/runtime/runtime_joystick.hpp"

namespace leash::runtime {

/// One still reading, stamped on the clock at every read.
template <class Device, class Value>
class StillSensor : public Device {
 public:
  StillSensor(const hal::Clock& clock, Value value) : clock_(clock), value_(value) {}
  Sample<Value> read() noexcept override { return {value_, clock_.now_s(), SampleStatus::ok}; }

 protected:
  const hal::Clock& clock_;
  Value value_;
};

class InMemoryPanServo final : public StillSensor<hal::PanServo, PanServoState> {
 public:
  using StillSensor::StillSensor;
  void command(float angle_rad, float /*speed_radps*/) noexcept override { value_.angle_rad = angle_rad; }
};

class InMemoryGripper final : public StillSensor<hal::Gripper, GripperState> {
 public:
  using StillSensor::StillSensor;
  void command(const GripperCommand& command) noexcept override { value_.width_m = command.width_m; }
};

class InMemoryWheels final : public StillSensor<hal::WheelMotors, WheelState> {
 public:
  using StillSensor::StillSensor;
  void command(float left_radps, float right_radps) noexcept override {
    value_.velocity_radps = {left_radps, right_radps};
    idle_ = false;
    ++commands_;
  }
  void stop() noexcept override {
    value_.velocity_radps = {0.0F, 0.0F};
    idle_ = true;
    ++stops_;
  }
  bool idle() const noexcept { return idle_; }
  std::uint64_t commands() const noexcept { return commands_; }
  std::uint64_t stops() const noexcept { return stops_; }
  const WheelState& state() const noexcept { return value_; }

 private:
  bool idle_ = true;
  std::uint64_t commands_ = 0;
  std::uint64_t stops_ = 0;
};

class InMemoryDevices final : public RobotDevices {
 public:
  InMemoryDevices(const RuntimeConfig& config, hal::Clock& clock);

  std::string configure() override;
  void poll(double /*now_s*/) noexcept override {}
  std::vector<ProbeReading> probe(double now_s) override;
  void activate() noexcept override { wheels_.command(0.0F, 0.0F); }
  void stop_motors() noexcept override { wheels_.stop(); }
  /// Counted only: the in-memory wheels belong to the loop thread (the wheels of a stalled loop stand still anyway).
  void emergency_stop() noexcept override { emergency_stops_.fetch_add(1); }
  bool motor_error() const noexcept override { return false; }
  void flush(double /*timeout_s*/) noexcept override {}
  hal::RobotIo& io() noexcept override { return io_; }
  RuntimeJoystick& teacher_joystick() noexcept override { return teacher_joystick_; }
  /// The wheels' last speeds and whether they are idle: wheels_idle=1 wheels_left_radps=0 ...
  std::string report() const override;

 private:
  StillSensor<hal::Compass, float> compass_;
  InMemoryPanServo pan_servo_;
  StillSensor<hal::Ultrasonic, float> ultrasonic_;
  InMemoryGripper gripper_;
  InMemoryWheels wheels_;
  StillSensor<hal::Joystick, JoystickState> joystick_;
  RuntimeJoystick teacher_joystick_;  ///< joystick_, or a gamepad through evdev, or remote teaching
  RuntimeCamera camera_;
  hal::RobotIo io_;
  DeviceReadings readings_;
  std::atomic<std::uint64_t> emergency_stops_{0};
};

}  // namespace leash::runtime
