#pragma once
// The device side of the IO node (leash's protocol, docs/can/protocol.md): the readings of its five devices go out
// as periodic frames at the documented rates, each message with its own rolling counter, plus the heartbeat; the
// Pan_Command and Gripper_Command frames come in. What the devices measure is not its business: the emulator's
// models or the simulator fill readings() and act on commands().

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/periodic_frame_watch.hpp"
#include "hal/can/emulator/periodic_schedule.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can::emulator {

/// The node's periodic frames.
enum class IoFrame : std::uint8_t { heartbeat, pan_status, compass, ultrasonic, gripper_status, joystick };
inline constexpr std::size_t kIoFrameCount = 6;

/// What the devices measure now; each message's counter is the device's own and ignored here.
struct IoNodeReadings {
  io_node::PanStatus pan{.status = io_node::DeviceStatus::ok};
  io_node::Compass compass{.status = io_node::DeviceStatus::ok};
  io_node::Ultrasonic ultrasonic{.range_m = 4.0F, .status = io_node::DeviceStatus::ok};
  io_node::GripperStatus gripper{.width_m = 0.10F, .status = io_node::DeviceStatus::ok};
  io_node::Joystick joystick{.connected = true, .status = io_node::DeviceStatus::ok};
};

/// The latest commands from leash.
struct IoNodeCommands {
  io_node::PanCommand pan;
  io_node::GripperCommand gripper;
  std::uint64_t pan_commands = 0;
  std::uint64_t gripper_commands = 0;
  std::uint64_t rejected = 0;  ///< command frames refused (wrong length, out of range)
};

struct IoNodeDeviceParameters {
  std::uint8_t node_id = 8;
  double tx_deadline_s = 0.005;  ///< a periodic frame not out by then is dropped: the next one is due soon
};

class IoNodeDevice final : public CanReceiver {
 public:
  /// Subscribes to Pan_Command and Gripper_Command; throws std::runtime_error when the bus refuses.
  IoNodeDevice(CanBus& bus, const IoNodeDeviceParameters& parameters, double start_s);

  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  /// Sends every frame that is due and not silenced.
  void tick(double now_s) noexcept;

  IoNodeReadings& readings() noexcept { return readings_; }
  const IoNodeCommands& commands() const noexcept { return commands_; }
  /// Whether leash's Pan_Command, sent every control step, came within two of its periods.
  bool leash_alive(double now_s) const noexcept { return !pan_command_watch_.stale(now_s); }
  /// Frames lost between leash and the node, by Pan_Command's counter.
  std::uint64_t lost_pan_commands() const noexcept { return pan_command_watch_.lost_frames(); }

  /// A silenced frame is not sent (its device stopped answering the node, or the node went quiet).
  void set_silent(IoFrame frame, bool silent) noexcept { silent_[static_cast<std::size_t>(frame)] = silent; }
  std::uint64_t sent(IoFrame frame) const noexcept { return sent_[static_cast<std::size_t>(frame)]; }
  /// Readings the codec refused (a value out of its range): not sent, counted.
  std::uint64_t encode_errors() const noexcept { return encode_errors_; }

 private:
  io_node::NodeState node_state() const noexcept;
  template <typename Message>
  void send(IoFrame frame, Message message, double now_s) noexcept;

  CanBus& bus_;
  IoNodeDeviceParameters parameters_;
  double start_s_;
  IoNodeReadings readings_;
  IoNodeCommands commands_;
  PeriodicFrameWatch pan_command_watch_{io_node::layouts::kPanCommand};
  std::array<PeriodicSchedule, kIoFrameCount> schedules_;
  std::array<bool, kIoFrameCount> silent_{};
  std::array<std::uint8_t, kIoFrameCount> counters_{};
  std::array<std::uint64_t, kIoFrameCount> sent_{};
  std::uint64_t encode_errors_ = 0;
};

}  // namespace leash::hal::can::emulator
