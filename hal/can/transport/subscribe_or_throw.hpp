#pragma once
// The set-up step every driver and emulated device shares: subscribe to one message of one node, or say why not.

#include <cstdint>

#include "hal/can/codec/signal_layout.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can {

/// Subscribes `receiver` to `message` of `node_id`. Throws std::runtime_error naming the frame id when the node id
/// is above 63 or the bus refuses (the id is taken or the table full): a set-up error, before the loop runs.
void subscribe_or_throw(CanBus& bus, std::uint8_t node_id, const MessageLayout& message, CanReceiver& receiver);

}  // namespace leash::hal::can
