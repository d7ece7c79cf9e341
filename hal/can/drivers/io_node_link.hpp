#pragma once
// What every IO-node driver needs to know about its node.

#include <cstdint>

#include "hal/can/codec/node_ids.hpp"
#include "hal/can/transport/subscribe_or_throw.hpp"

namespace leash::hal::can {

struct IoNodeLink {
  std::uint8_t node_id = CanNodeIds{}.io_node;  ///< 8, as docs/can/leash.dbc is written
  /// A device whose status frame has not come for this many of its periods reads stale (docs/can/protocol.md).
  double stale_after_periods = 2.0;
  /// A command not on the wire this long after it was given is dropped: by then the next control step sends anew.
  double tx_deadline_s = 0.02;
};

}  // namespace leash::hal::can
