#pragma once
// Every message type of the CAN codec, for tests, the cantools cross-check tool and the benchmark: the type lists,
// one decode<M>() for both protocols, and a typical valid message of each type.

#include <cstdint>
#include <tuple>
#include <type_traits>

#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/codec/node_ids.hpp"
#include "hal/can/codec/odrive_messages.hpp"

namespace leash::test {

namespace can = leash::hal::can;

using OdriveMessages = std::tuple<can::odrive::Heartbeat, can::odrive::Estop, can::odrive::SetAxisState,
                                  can::odrive::EncoderEstimates, can::odrive::SetControllerMode,
                                  can::odrive::SetInputVel, can::odrive::ClearErrors>;
using IoNodeMessages = std::tuple<can::io_node::Heartbeat, can::io_node::PanCommand, can::io_node::GripperCommand,
                                  can::io_node::PanStatus, can::io_node::Compass, can::io_node::Ultrasonic,
                                  can::io_node::GripperStatus, can::io_node::Joystick>;

template <typename Message, typename List>
struct IsOneOf;
template <typename Message, typename... Types>
struct IsOneOf<Message, std::tuple<Types...>> : std::bool_constant<(std::is_same_v<Message, Types> || ...)> {};

template <typename Message>
inline constexpr bool kIsOdrive = IsOneOf<Message, OdriveMessages>::value;

template <typename Message>
can::Decoded<Message> decode(std::uint8_t node_id, const can::CanFrame& frame) noexcept {
  if constexpr (kIsOdrive<Message>) {
    return can::odrive::decode<Message>(node_id, frame);
  } else {
    return can::io_node::decode<Message>(node_id, frame);
  }
}

/// The node a message of this type belongs to, for `ids`.
template <typename Message>
std::uint8_t node_of(const can::CanNodeIds& ids, bool right_axis = false) noexcept {
  if constexpr (kIsOdrive<Message>) {
    return right_axis ? ids.right_axis : ids.left_axis;
  } else {
    return ids.io_node;
  }
}

/// A typical valid message of each type, with every field away from its default.
template <typename Message>
Message sample();

template <>
inline can::odrive::Heartbeat sample<can::odrive::Heartbeat>() { return {.axis_error = 0x40, .axis_state = 8}; }
template <>
inline can::odrive::Estop sample<can::odrive::Estop>() { return {}; }
template <>
inline can::odrive::SetAxisState sample<can::odrive::SetAxisState>() {
  return {.requested_state = can::odrive::AxisState::closed_loop_control};
}
template <>
inline can::odrive::EncoderEstimates sample<can::odrive::EncoderEstimates>() {
  return {.pos_estimate_rev = 12.5F, .vel_estimate_revps = -1.75F};
}
template <>
inline can::odrive::SetControllerMode sample<can::odrive::SetControllerMode>() {
  return {.control_mode = can::odrive::ControlMode::velocity_control, .input_mode = can::odrive::InputMode::vel_ramp};
}
template <>
inline can::odrive::SetInputVel sample<can::odrive::SetInputVel>() {
  return {.input_vel_revps = 1.5F, .input_torque_ff_nm = 0.25F};
}
template <>
inline can::odrive::ClearErrors sample<can::odrive::ClearErrors>() { return {}; }
template <>
inline can::io_node::Heartbeat sample<can::io_node::Heartbeat>() {
  return {.uptime_ms = 123456789, .node_state = can::io_node::NodeState::operational, .protocol_version = 1,
          .counter = 16};
}
template <>
inline can::io_node::PanCommand sample<can::io_node::PanCommand>() {
  return {.target_angle_rad = -0.5236F, .speed_limit_radps = 6.0F, .counter = 200};
}
template <>
inline can::io_node::GripperCommand sample<can::io_node::GripperCommand>() {
  return {.motion = can::io_node::GripperMotion::close, .target_width_m = 0.03F, .counter = 1};
}
template <>
inline can::io_node::PanStatus sample<can::io_node::PanStatus>() {
  return {.angle_rad = 2.618F, .moving = true, .status = can::io_node::DeviceStatus::ok, .counter = 255};
}
template <>
inline can::io_node::Compass sample<can::io_node::Compass>() {
  return {.heading_rad = 1.5708F, .status = can::io_node::DeviceStatus::ok, .counter = 7};
}
template <>
inline can::io_node::Ultrasonic sample<can::io_node::Ultrasonic>() {
  return {.range_m = 4.0F, .status = can::io_node::DeviceStatus::out_of_range, .counter = 3};
}
template <>
inline can::io_node::GripperStatus sample<can::io_node::GripperStatus>() {
  return {.width_m = 0.06F, .width_state = can::io_node::GripperWidthState::big,
          .status = can::io_node::DeviceStatus::fault, .counter = 9};
}
template <>
inline can::io_node::Joystick sample<can::io_node::Joystick>() {
  return {.axes = {1.0F, -1.0F, 0.15F, -0.5F}, .buttons = 0b101, .connected = true,
          .status = can::io_node::DeviceStatus::ok, .counter = 42};
}

}  // namespace leash::test
