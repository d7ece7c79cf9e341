#include "hal/can/drivers/can_compass.hpp"

namespace leash::hal::can {

CanCompass::CanCompass(CanBus& bus, const Clock& clock, const IoNodeLink& link)
    : bus_(bus),
      clock_(clock),
      link_(link),
      sample_(io_node::layouts::kCompass, link.stale_after_periods) {
  subscribe_or_throw(bus, link.node_id, io_node::layouts::kCompass, *this);
}

CodecError CanCompass::receive(const CanFrame& frame, double now_s) noexcept {
  return receive_device_frame<io_node::Compass>(link_.node_id, frame, now_s, sample_,
                                                [](const io_node::Compass& message, float& heading_rad) {
                                                  heading_rad = message.heading_rad;
                                                  return to_sample_status(message.status);
                                                });
}

}  // namespace leash::hal::can
