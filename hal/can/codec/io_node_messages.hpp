#pragma once
// The IO node's messages (docs/can/protocol.md): the pan servo, compass, ultrasonic sensor, gripper and the teacher's
// joystick on one microcontroller board. Every frame carries a rolling counter, +1 per frame of that message, and
// every status frame the status of its device.
//
//   const Encoded frame = io_node::encode(ids.io_node, io_node::PanCommand{.target_angle_rad = 0.52F, ...});
//   const auto compass = io_node::decode<io_node::Compass>(ids.io_node, received);
//   if (compass.ok()) use(compass.message.heading_rad, compass.message.status);
//
// Every function is noexcept, allocates nothing and accepts any frame. Each message lists its signals once, in
// fields(), for both directions.

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/codec_result.hpp"
#include "hal/can/codec/io_node_layouts.hpp"
#include "hal/can/codec/message_codec.hpp"

namespace leash::hal::can::io_node {

/// The version of this protocol the codec speaks, sent in the heartbeat.
inline constexpr std::uint8_t kProtocolVersion = 1;

/// A device's own view of its measurement; numbered like leash::SampleStatus, which a driver maps it to (no_data
/// becomes stale).
enum class DeviceStatus : std::uint8_t {
  ok = 0,
  no_data = 1,       ///< no measurement yet, or the device stopped answering the node
  out_of_range = 2,  ///< the device answered with a value outside its physical range
  fault = 3,         ///< the device reports an error
};

enum class NodeState : std::uint8_t {
  booting = 0,      ///< not every device has reported yet
  operational = 1,  ///< every device ok
  degraded = 2,     ///< some device status is not ok
  fault = 3,        ///< the node itself failed (its own watchdog, configuration)
};

enum class GripperMotion : std::uint8_t { open = 0, close = 1 };

/// What the jaws hold.
enum class GripperWidthState : std::uint8_t { none = 0, small = 1, big = 2 };

/// Node -> leash, every 100 ms.
struct Heartbeat {
  static constexpr const MessageLayout& kLayout = layouts::kHeartbeat;

  std::uint32_t uptime_ms = 0;  ///< since the node started; going down means it restarted
  NodeState node_state = NodeState::booting;
  std::uint8_t protocol_version = kProtocolVersion;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.integer(signals::kUptime, uptime_ms);
    fields.integer(signals::kNodeState, node_state);
    fields.integer(signals::kProtocolVersion, protocol_version);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const Heartbeat&) const = default;
};

/// leash -> node, every control step (50 ms).
struct PanCommand {
  static constexpr const MessageLayout& kLayout = layouts::kPanCommand;

  float target_angle_rad = 0.0F;   ///< [-pi, pi] from the robot's forward axis, counter-clockwise positive
  float speed_limit_radps = 0.0F;  ///< [0.001, 20]: it must be positive
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.scaled(signals::kTargetAngle, target_angle_rad);
    fields.scaled(signals::kSpeedLimit, speed_limit_radps);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const PanCommand&) const = default;
};

/// leash -> node, when the teacher presses a gripper button.
struct GripperCommand {
  static constexpr const MessageLayout& kLayout = layouts::kGripperCommand;

  GripperMotion motion = GripperMotion::open;
  float target_width_m = 0.0F;  ///< [0, 0.25]; closing stops earlier on an object
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.integer(signals::kMotion, motion);
    fields.scaled(signals::kTargetWidth, target_width_m);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const GripperCommand&) const = default;
};

/// Node -> leash, every 20 ms.
struct PanStatus {
  static constexpr const MessageLayout& kLayout = layouts::kPanStatus;

  float angle_rad = 0.0F;  ///< [-pi, pi] from the robot's forward axis, counter-clockwise positive
  bool moving = false;     ///< not yet settled on the last target
  DeviceStatus status = DeviceStatus::no_data;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.scaled(signals::kAngle, angle_rad);
    fields.flag(signals::kMoving, moving);
    fields.integer(signals::kStatus, status);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const PanStatus&) const = default;
};

/// `heading_rad`, or 0 for a heading within half a step below 2 pi: the same direction, which the signal's range
/// (2 pi itself is outside it) can carry.
float heading_on_the_wire_rad(float heading_rad) noexcept;

/// Node -> leash, every 20 ms.
struct Compass {
  static constexpr const MessageLayout& kLayout = layouts::kCompass;

  /// [0, 2 pi), counter-clockwise from the compass reference. The encoder sends a heading within half a step below
  /// 2 pi as 0, the same direction, since 2 pi itself is outside the signal's range.
  float heading_rad = 0.0F;
  DeviceStatus status = DeviceStatus::no_data;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    if constexpr (Fields::kWriting) heading_rad = heading_on_the_wire_rad(heading_rad);  // encode's own copy
    fields.scaled(signals::kHeading, heading_rad);
    fields.integer(signals::kStatus, status);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const Compass&) const = default;
};

/// Node -> leash, every 50 ms.
struct Ultrasonic {
  static constexpr const MessageLayout& kLayout = layouts::kUltrasonic;

  float range_m = 0.0F;  ///< [0, 10]; the sensor's maximum range, ok, when nothing echoes
  DeviceStatus status = DeviceStatus::no_data;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.scaled(signals::kRange, range_m);
    fields.integer(signals::kStatus, status);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const Ultrasonic&) const = default;
};

/// Node -> leash, every 100 ms.
struct GripperStatus {
  static constexpr const MessageLayout& kLayout = layouts::kGripperStatus;

  float width_m = 0.0F;  ///< [0, 0.25] between the jaws
  GripperWidthState width_state = GripperWidthState::none;
  DeviceStatus status = DeviceStatus::no_data;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    fields.scaled(signals::kWidth, width_m);
    fields.integer(signals::kWidthState, width_state);
    fields.integer(signals::kStatus, status);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const GripperStatus&) const = default;
};

/// Node -> leash, every 20 ms: the teacher's pad.
struct Joystick {
  static constexpr const MessageLayout& kLayout = layouts::kJoystick;
  static constexpr int kAxisCount = 4;

  /// Unitless in [-1, 1], steps of 0.01; axes[0] is the turn axis, positive counter-clockwise.
  std::array<float, kAxisCount> axes{};
  std::uint16_t buttons = 0;  ///< bit i set while button i is pressed (16 buttons on the wire)
  bool connected = false;     ///< an unplugged pad is status ok with connected false
  DeviceStatus status = DeviceStatus::no_data;
  std::uint8_t counter = 0;

  template <typename Fields>
  void fields(Fields& fields) noexcept {
    for (std::size_t i = 0; i < signals::kJoystickAxes.size(); ++i) fields.scaled(signals::kJoystickAxes[i], axes[i]);
    fields.integer(signals::kButtons, buttons);
    fields.integer(signals::kStatus, status);
    fields.flag(signals::kConnected, connected);
    fields.integer(signals::kCounter, counter);
  }

  bool operator==(const Joystick&) const = default;
};

// encode(node_id, message) and decode<Message>(node_id, frame), the same for every message (message_codec.hpp).
// Errors: invalid_node_id, wrong_id and wrong_length (decode), not_finite (NaN or infinity), out_of_range (a value
// outside its signal's range, or no enumerator of its type).
using can::decode;
using can::encode;

}  // namespace leash::hal::can::io_node
