#pragma once
// The IO node's own health from its Io_Heartbeat (100 ms): its state, restarts (uptime going down), a protocol
// version other than the codec's, and silence. No hal/ device reads it; the runtime and its logs do, and a node that
// restarted explains a burst of lost frames in the device drivers.

#include <cstdint>

#include "firmware/io/sample.hpp"
#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/drivers/periodic_frame_watch.hpp"
#include "hal/can/transport/can_bus.hpp"

namespace leash::hal::can {

class IoNodeHeartbeat final : public CanReceiver {
 public:
  /// Subscribes to the node's Io_Heartbeat; throws std::runtime_error when the bus refuses.
  IoNodeHeartbeat(CanBus& bus, const IoNodeLink& link = {});

  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  /// stale (no heartbeat within two periods), fault (node state Fault, or a protocol version the codec does not
  /// speak), ok otherwise: Booting and Degraded are the node's summary of its devices, which their drivers report.
  SampleStatus status(double now_s) const noexcept;
  io_node::NodeState node_state() const noexcept { return node_state_; }
  std::uint32_t uptime_ms() const noexcept { return uptime_ms_; }
  std::uint64_t restarts() const noexcept { return restarts_; }
  std::uint8_t protocol_version() const noexcept { return protocol_version_; }
  const PeriodicFrameWatch& watch() const noexcept { return watch_; }

 private:
  IoNodeLink link_;
  PeriodicFrameWatch watch_;
  io_node::NodeState node_state_ = io_node::NodeState::booting;
  std::uint32_t uptime_ms_ = 0;
  std::uint8_t protocol_version_ = io_node::kProtocolVersion;
  std::uint64_t restarts_ = 0;
};

}  // namespace leash::hal::can
