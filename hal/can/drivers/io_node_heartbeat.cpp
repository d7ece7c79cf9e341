#include "hal/can/drivers/io_node_heartbeat.hpp"

namespace leash::hal::can {

IoNodeHeartbeat::IoNodeHeartbeat(CanBus& bus, const IoNodeLink& link)
    : link_(link), watch_(io_node::layouts::kHeartbeat, link.stale_after_periods) {
  subscribe_or_throw(bus, link.node_id, io_node::layouts::kHeartbeat, *this);
}

CodecError IoNodeHeartbeat::receive(const CanFrame& frame, double now_s) noexcept {
  const Decoded<io_node::Heartbeat> decoded = io_node::decode<io_node::Heartbeat>(link_.node_id, frame);
  if (!decoded.ok()) return decoded.error;
  if (watch_.frames() > 0 && decoded.message.uptime_ms < uptime_ms_) ++restarts_;
  watch_.arrived(now_s, decoded.message.counter);
  node_state_ = decoded.message.node_state;
  uptime_ms_ = decoded.message.uptime_ms;
  protocol_version_ = decoded.message.protocol_version;
  return CodecError::none;
}

SampleStatus IoNodeHeartbeat::status(double now_s) const noexcept {
  if (watch_.stale(now_s)) return SampleStatus::stale;
  const bool fault = node_state_ == io_node::NodeState::fault || protocol_version_ != io_node::kProtocolVersion;
  return fault ? SampleStatus::fault : SampleStatus::ok;
}

}  // namespace leash::hal::can
