#pragma once
// leash's CAN devices without hardware: two ODrive axes and the IO node on one bus, with toy physics in place of
// motors and servos. The axes integrate their commanded velocity into the encoder estimates; the pan servo and the
// gripper move toward their commands at a fixed speed; compass, ultrasonic and joystick read what readings() holds.
// The device side (OdriveAxisDevice, IoNodeDevice) is apart from the physics here, so the simulator's CAN bridge
// can drive the same devices from Bullet instead.
//
//   SocketCanTransport bus;  Emulator emulator(bus, {}, clock.now_s());  bus.open("vcan0");
//   for (;;) { const double now_s = clock.now_s(); bus.poll(now_s); emulator.step(now_s); }

#include <optional>

#include "firmware/io/device_values.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/emulator/io_node_device.hpp"
#include "hal/can/emulator/odrive_axis_device.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can::emulator {

struct EmulatorParameters {
  CanNodeIds ids;
  bool play_axes = true;
  bool play_io_node = true;
  bool firmware_flags = true;  ///< heartbeats with firmware 0.5.2's flag bits (OdriveAxisDeviceParameters)
  float initial_heading_rad = 0.0F;  ///< what the compass reads until readings() change it
  float initial_range_m = 4.0F;      ///< what the ultrasonic sensor reads (nothing in its range)
  float gripper_speed_mps = 0.10F;
  /// Closing stops at the commanded width; the jaws then hold a small object when it is nearer this width than the
  /// big one's (the controller's GripperParameters: 0.03 and 0.06 m).
  float small_object_width_m = 0.03F;
  float big_object_width_m = 0.06F;
};

class Emulator {
 public:
  /// Subscribes the played devices to the bus; throws std::runtime_error when it refuses (node ids clash).
  Emulator(CanBus& bus, const EmulatorParameters& parameters, double start_s);

  /// Moves the physics on to now_s (commands taken by the bus's poll() since the last step apply from now), then
  /// sends every frame that is due.
  void step(double now_s) noexcept;

  /// nullptr when the device is not played.
  OdriveAxisDevice* axis(WheelSide side) noexcept;
  IoNodeDevice* io_node() noexcept { return io_node_ ? &*io_node_ : nullptr; }

 private:
  void move_axes(float dt_s) noexcept;
  void move_io_devices(float dt_s) noexcept;

  EmulatorParameters parameters_;
  std::optional<OdriveAxisDevice> left_;
  std::optional<OdriveAxisDevice> right_;
  std::optional<IoNodeDevice> io_node_;
  double last_s_;
  std::uint64_t gripper_commands_seen_ = 0;
  float gripper_target_m_ = 0.10F;
  bool gripper_closing_ = false;
};

}  // namespace leash::hal::can::emulator
