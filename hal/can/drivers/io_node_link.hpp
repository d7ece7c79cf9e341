#pragma once
// What every IO-node driver needs to know about its node, and the set-up step they share.

#include <cstdint>

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/codec/signal_layout.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can {

struct IoNodeLink {
  std::uint8_t node_id = CanNodeIds{}.io_node;  ///< 8, as docs/can/leash.dbc is written
  /// A device whose status frame has not come for this many of its periods reads stale (docs/can/protocol.md).
  double stale_after_periods = 2.0;
  /// A command not on the wire this long after it was given is dropped: by then the next control step sends anew.
  double tx_deadline_s = 0.02;
};

/// Subscribes `receiver` to `message` of `node_id`. Throws std::runtime_error naming the frame id when the bus
/// refuses (the id is taken or the table full): a set-up error, before the control loop runs.
void subscribe_or_throw(CanBus& bus, std::uint8_t node_id, const MessageLayout& message, CanReceiver& receiver);

}  // namespace leash::hal::can
