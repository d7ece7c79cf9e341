#pragma once
// The robot on its CAN bus: SocketCAN, the CAN drivers bound by CanRobot, the IO node's heartbeat, and the camera
// beside them.

#include <memory>
#include <string>
#include <vector>

#include "hal/can/drivers/can_robot.hpp"
#include "hal/can/drivers/odrive_emergency_stop.hpp"
#include "hal/can/transport/socketcan_transport.hpp"
#include "host/runtime/device_readings.hpp"
#include "host/runtime/robot_devices.hpp"
#include "host/runtime/runtime_camera.hpp"
#include "host/runtime/runtime_joystick.hpp"

namespace leash::runtime {

class CanDevices final : public RobotDevices {
 public:
  CanDevices(const RuntimeConfig& config, hal::Clock& clock);

  std::string configure() override;
  void poll(double now_s) noexcept override { bus_.poll(now_s); }
  std::vector<ProbeReading> probe(double now_s) override;
  void activate() noexcept override { robot_.wheels.start(); }
  void stop_motors() noexcept override { robot_.wheels.stop(); }
  void emergency_stop() noexcept override { emergency_stop_.send(); }
  bool motor_error() const noexcept override;
  void flush(double timeout_s) noexcept override;
  hal::RobotIo& io() noexcept override { return io_; }
  RuntimeJoystick& teacher_joystick() noexcept override { return joystick_; }
  std::string report() const override;

 private:
  std::string interface_;
  hal::Clock& clock_;
  hal::can::SocketCanTransport bus_;
  RuntimeCamera camera_;
  hal::can::CanRobot robot_;
  hal::can::CanNodeIds node_ids_;
  hal::can::OdriveEmergencyStop emergency_stop_;
  RuntimeJoystick joystick_;
  hal::RobotIo io_;  ///< CanRobot's, with the joystick the config names
  DeviceReadings readings_;
};

}  // namespace leash::runtime
