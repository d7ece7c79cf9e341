#include "hal/can/drivers/can_ultrasonic.hpp"

namespace leash::hal::can {

CanUltrasonic::CanUltrasonic(CanBus& bus, const Clock& clock, const CanUltrasonicParameters& parameters)
    : bus_(bus),
      clock_(clock),
      parameters_(parameters),
      sample_(io_node::layouts::kUltrasonic, parameters.link.stale_after_periods) {
  subscribe_or_throw(bus, parameters.link.node_id, io_node::layouts::kUltrasonic, *this);
}

CodecError CanUltrasonic::receive(const CanFrame& frame, double now_s) noexcept {
  const float min_range_m = parameters_.min_range_m;
  return receive_device_frame<io_node::Ultrasonic>(
      parameters_.link.node_id, frame, now_s, sample_,
      [min_range_m](const io_node::Ultrasonic& message, float& range_m) {
        range_m = message.range_m;
        const SampleStatus status = to_sample_status(message.status);
        return status == SampleStatus::ok && range_m < min_range_m ? SampleStatus::out_of_range : status;
      });
}

}  // namespace leash::hal::can
