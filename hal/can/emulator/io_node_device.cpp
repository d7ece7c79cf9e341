#include "hal/can/emulator/io_node_device.hpp"

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/subscribe_or_throw.hpp"

namespace leash::hal::can::emulator {
namespace {

PeriodicSchedule schedule_of(const MessageLayout& layout) noexcept {
  return PeriodicSchedule(layout.cycle_time_ms * 1e-3);
}

}  // namespace

IoNodeDevice::IoNodeDevice(CanBus& bus, const IoNodeDeviceParameters& parameters, double start_s)
    : bus_(bus),
      parameters_(parameters),
      start_s_(start_s),
      schedules_{schedule_of(io_node::layouts::kHeartbeat), schedule_of(io_node::layouts::kPanStatus),
                 schedule_of(io_node::layouts::kCompass), schedule_of(io_node::layouts::kUltrasonic),
                 schedule_of(io_node::layouts::kGripperStatus), schedule_of(io_node::layouts::kJoystick)} {
  subscribe_or_throw(bus, parameters.node_id, io_node::layouts::kPanCommand, *this);
  subscribe_or_throw(bus, parameters.node_id, io_node::layouts::kGripperCommand, *this);
}

CodecError IoNodeDevice::receive(const CanFrame& frame, double now_s) noexcept {
  if (message_id_of(frame.id) == io_node::layouts::kPanCommand.message_id) {
    const auto decoded = io_node::decode<io_node::PanCommand>(parameters_.node_id, frame);
    if (!decoded.ok()) {
      ++commands_.rejected;
      return decoded.error;
    }
    pan_command_watch_.arrived(now_s, decoded.message.counter);
    commands_.pan = decoded.message;
    ++commands_.pan_commands;
    return CodecError::none;
  }
  const auto decoded = io_node::decode<io_node::GripperCommand>(parameters_.node_id, frame);
  if (!decoded.ok()) {
    ++commands_.rejected;
    return decoded.error;
  }
  commands_.gripper = decoded.message;
  ++commands_.gripper_commands;
  return CodecError::none;
}

io_node::NodeState IoNodeDevice::node_state() const noexcept {
  for (std::size_t frame = 1; frame < kIoFrameCount; ++frame) {
    if (sent_[frame] == 0) return io_node::NodeState::booting;
  }
  const bool all_ok = readings_.pan.status == io_node::DeviceStatus::ok &&
                      readings_.compass.status == io_node::DeviceStatus::ok &&
                      readings_.ultrasonic.status == io_node::DeviceStatus::ok &&
                      readings_.gripper.status == io_node::DeviceStatus::ok &&
                      readings_.joystick.status == io_node::DeviceStatus::ok;
  return all_ok ? io_node::NodeState::operational : io_node::NodeState::degraded;
}

template <typename Message>
void IoNodeDevice::send(IoFrame frame, Message message, double now_s) noexcept {
  const auto index = static_cast<std::size_t>(frame);
  if (!schedules_[index].due(now_s) || silent_[index]) return;
  message.counter = counters_[index];
  const Encoded encoded = io_node::encode(parameters_.node_id, message);
  if (!encoded.ok()) {
    ++encode_errors_;
    return;
  }
  // The counter counts frames sent, so a frame the bus drops shows as a skip at the receiver.
  ++counters_[index];
  if (bus_.send(encoded.frame, now_s + parameters_.tx_deadline_s)) ++sent_[index];
}

void IoNodeDevice::tick(double now_s) noexcept {
  const auto uptime_ms = static_cast<std::uint32_t>((now_s - start_s_) * 1e3);
  send(IoFrame::heartbeat, io_node::Heartbeat{.uptime_ms = uptime_ms, .node_state = node_state()}, now_s);
  send(IoFrame::pan_status, readings_.pan, now_s);
  send(IoFrame::compass, readings_.compass, now_s);
  send(IoFrame::ultrasonic, readings_.ultrasonic, now_s);
  send(IoFrame::gripper_status, readings_.gripper, now_s);
  send(IoFrame::joystick, readings_.joystick, now_s);
}

}  // namespace leash::hal::can::emulator
