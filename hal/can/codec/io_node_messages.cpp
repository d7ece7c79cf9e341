#include "hal/can/codec/io_node_messages.hpp"

#include <cstddef>

#include "hal/can/codec/frame_packing.hpp"

namespace leash::hal::can::io_node {

namespace {

template <typename Enum>
std::int64_t raw(Enum value) noexcept {
  return static_cast<std::int64_t>(value);
}

/// 2 pi as a float rounds up; a heading equal to it is still a full turn.
constexpr float kFullTurn_rad = 6.2831855F;
/// Headings from here to a full turn round to raw 62832, which is 2 pi.
constexpr float kRoundsToFullTurn_rad =
    static_cast<float>((static_cast<double>(signals::kHeading.raw_maximum) + 0.5) * signals::kHeading.factor);

}  // namespace

Encoded encode(std::uint8_t node_id, const Heartbeat& message) noexcept {
  FrameWriter writer(node_id, Heartbeat::kLayout);
  writer.put_integer(signals::kUptime, message.uptime_ms);
  writer.put_integer(signals::kNodeState, raw(message.node_state));
  writer.put_integer(signals::kProtocolVersion, message.protocol_version);
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const PanCommand& message) noexcept {
  FrameWriter writer(node_id, PanCommand::kLayout);
  writer.put_scaled(signals::kTargetAngle, message.target_angle_rad);
  writer.put_scaled(signals::kSpeedLimit, message.speed_limit_radps);
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const GripperCommand& message) noexcept {
  FrameWriter writer(node_id, GripperCommand::kLayout);
  writer.put_integer(signals::kMotion, raw(message.motion));
  writer.put_scaled(signals::kTargetWidth, message.target_width_m);
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const PanStatus& message) noexcept {
  FrameWriter writer(node_id, PanStatus::kLayout);
  writer.put_scaled(signals::kAngle, message.angle_rad);
  writer.put_flag(signals::kMoving, message.moving);
  writer.put_integer(signals::kStatus, raw(message.status));
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const Compass& message) noexcept {
  FrameWriter writer(node_id, Compass::kLayout);
  const bool full_turn = message.heading_rad >= kRoundsToFullTurn_rad && message.heading_rad <= kFullTurn_rad;
  writer.put_scaled(signals::kHeading, full_turn ? 0.0F : message.heading_rad);
  writer.put_integer(signals::kStatus, raw(message.status));
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const Ultrasonic& message) noexcept {
  FrameWriter writer(node_id, Ultrasonic::kLayout);
  writer.put_scaled(signals::kRange, message.range_m);
  writer.put_integer(signals::kStatus, raw(message.status));
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const GripperStatus& message) noexcept {
  FrameWriter writer(node_id, GripperStatus::kLayout);
  writer.put_scaled(signals::kWidth, message.width_m);
  writer.put_integer(signals::kWidthState, raw(message.width_state));
  writer.put_integer(signals::kStatus, raw(message.status));
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

Encoded encode(std::uint8_t node_id, const Joystick& message) noexcept {
  FrameWriter writer(node_id, Joystick::kLayout);
  for (std::size_t i = 0; i < signals::kJoystickAxes.size(); ++i) {
    writer.put_scaled(signals::kJoystickAxes[i], message.axes[i]);
  }
  writer.put_integer(signals::kButtons, message.buttons);
  writer.put_integer(signals::kStatus, raw(message.status));
  writer.put_flag(signals::kConnected, message.connected);
  writer.put_integer(signals::kCounter, message.counter);
  return writer.finish();
}

template <>
Decoded<Heartbeat> decode<Heartbeat>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Heartbeat::kLayout, frame);
  Heartbeat message;
  message.uptime_ms = static_cast<std::uint32_t>(reader.integer(signals::kUptime));
  message.node_state = static_cast<NodeState>(reader.integer(signals::kNodeState));
  message.protocol_version = static_cast<std::uint8_t>(reader.integer(signals::kProtocolVersion));
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<PanCommand> decode<PanCommand>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, PanCommand::kLayout, frame);
  PanCommand message;
  message.target_angle_rad = reader.scaled(signals::kTargetAngle);
  message.speed_limit_radps = reader.scaled(signals::kSpeedLimit);
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<GripperCommand> decode<GripperCommand>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, GripperCommand::kLayout, frame);
  GripperCommand message;
  message.motion = static_cast<GripperMotion>(reader.integer(signals::kMotion));
  message.target_width_m = reader.scaled(signals::kTargetWidth);
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<PanStatus> decode<PanStatus>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, PanStatus::kLayout, frame);
  PanStatus message;
  message.angle_rad = reader.scaled(signals::kAngle);
  message.moving = reader.flag(signals::kMoving);
  message.status = static_cast<DeviceStatus>(reader.integer(signals::kStatus));
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<Compass> decode<Compass>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Compass::kLayout, frame);
  Compass message;
  message.heading_rad = reader.scaled(signals::kHeading);
  message.status = static_cast<DeviceStatus>(reader.integer(signals::kStatus));
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<Ultrasonic> decode<Ultrasonic>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Ultrasonic::kLayout, frame);
  Ultrasonic message;
  message.range_m = reader.scaled(signals::kRange);
  message.status = static_cast<DeviceStatus>(reader.integer(signals::kStatus));
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<GripperStatus> decode<GripperStatus>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, GripperStatus::kLayout, frame);
  GripperStatus message;
  message.width_m = reader.scaled(signals::kWidth);
  message.width_state = static_cast<GripperWidthState>(reader.integer(signals::kWidthState));
  message.status = static_cast<DeviceStatus>(reader.integer(signals::kStatus));
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

template <>
Decoded<Joystick> decode<Joystick>(std::uint8_t node_id, const CanFrame& frame) noexcept {
  FrameReader reader(node_id, Joystick::kLayout, frame);
  Joystick message;
  for (std::size_t i = 0; i < signals::kJoystickAxes.size(); ++i) {
    message.axes[i] = reader.scaled(signals::kJoystickAxes[i]);
  }
  message.buttons = static_cast<std::uint16_t>(reader.integer(signals::kButtons));
  message.status = static_cast<DeviceStatus>(reader.integer(signals::kStatus));
  message.connected = reader.flag(signals::kConnected);
  message.counter = static_cast<std::uint8_t>(reader.integer(signals::kCounter));
  return reader.finish(message);
}

}  // namespace leash::hal::can::io_node
