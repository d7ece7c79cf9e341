#include "hal/can/drivers/can_pan_servo.hpp"

#include <cmath>

namespace leash::hal::can {

CanPanServo::CanPanServo(CanBus& bus, const Clock& clock, const CanPanServoParameters& parameters)
    : bus_(bus),
      clock_(clock),
      parameters_(parameters),
      sample_(io_node::layouts::kPanStatus, parameters.link.stale_after_periods) {
  subscribe_or_throw(bus, parameters.link.node_id, io_node::layouts::kPanStatus, *this);
}

void CanPanServo::command(float angle_rad, float speed_radps) noexcept {
  const Encoded encoded = io_node::encode(
      parameters_.link.node_id,
      io_node::PanCommand{.target_angle_rad = angle_rad, .speed_limit_radps = speed_radps, .counter = counter_});
  if (!encoded.ok() || !bus_.send(encoded.frame, clock_.now_s() + parameters_.link.tx_deadline_s)) {
    ++dropped_commands_;
    return;
  }
  ++counter_;
}

CodecError CanPanServo::receive(const CanFrame& frame, double now_s) noexcept {
  const float max_angle_rad = parameters_.max_angle_rad;
  return receive_device_frame<io_node::PanStatus>(
      parameters_.link.node_id, frame, now_s, sample_,
      [max_angle_rad](const io_node::PanStatus& message, PanServoState& state) {
        state = {message.angle_rad, message.moving};
        const SampleStatus status = to_sample_status(message.status);
        return status == SampleStatus::ok && std::fabs(state.angle_rad) > max_angle_rad ? SampleStatus::out_of_range
                                                                                         : status;
      });
}

}  // namespace leash::hal::can
