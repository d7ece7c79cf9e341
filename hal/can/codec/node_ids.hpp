#pragma once
// Who is who on the bus. Every leash frame id is (node_id << 5) | message_id: ODrive's CAN Simple scheme, which the
// IO node follows too, so one filter per node (mask 0x7E0) selects everything a node sends.

#include <cstdint>

namespace leash::hal::can {

inline constexpr std::uint32_t kMessageIdBits = 5;
inline constexpr std::uint32_t kMessageIdMask = (1U << kMessageIdBits) - 1U;
/// Six bits of node id and five of message id fill the 11-bit standard identifier.
inline constexpr std::uint8_t kMaxNodeId = 63;

/// The node ids of the three devices on leash's bus. The defaults are the ids docs/can/leash.dbc is written for.
struct CanNodeIds {
  std::uint8_t left_axis = 0;   ///< ODrive axis of the left wheel: its axis.config.can.node_id
  std::uint8_t right_axis = 1;  ///< ODrive axis of the right wheel
  std::uint8_t io_node = 8;     ///< the IO node (frame ids 0x100 to 0x11F), clear of the ODrive nodes 0 to 7
};

/// Every id fits six bits and no two devices share one.
constexpr bool valid(const CanNodeIds& ids) noexcept {
  return ids.left_axis <= kMaxNodeId && ids.right_axis <= kMaxNodeId && ids.io_node <= kMaxNodeId &&
         ids.left_axis != ids.right_axis && ids.left_axis != ids.io_node && ids.right_axis != ids.io_node;
}

/// The frame id of `message_id` sent by or to `node_id`; both must be in range (the encoders check).
constexpr std::uint32_t frame_id(std::uint8_t node_id, std::uint8_t message_id) noexcept {
  return (static_cast<std::uint32_t>(node_id) << kMessageIdBits) | (message_id & kMessageIdMask);
}

constexpr std::uint8_t node_id_of(std::uint32_t id) noexcept {
  return static_cast<std::uint8_t>((id >> kMessageIdBits) & kMaxNodeId);
}

constexpr std::uint8_t message_id_of(std::uint32_t id) noexcept {
  return static_cast<std::uint8_t>(id & kMessageIdMask);
}

}  // namespace leash::hal::can
