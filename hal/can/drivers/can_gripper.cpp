#include "hal/can/drivers/can_gripper.hpp"

namespace leash::hal::can {

CanGripper::CanGripper(CanBus& bus, const Clock& clock, const CanGripperParameters& parameters)
    : bus_(bus),
      clock_(clock),
      parameters_(parameters),
      sample_(io_node::layouts::kGripperStatus, parameters.link.stale_after_periods) {
  subscribe_or_throw(bus, parameters.link.node_id, io_node::layouts::kGripperStatus, *this);
}

void CanGripper::command(const GripperCommand& command) noexcept {
  if (command.action == GripperAction::hold_current) return;
  const io_node::GripperMotion motion =
      command.action == GripperAction::open ? io_node::GripperMotion::open : io_node::GripperMotion::close;
  const Encoded encoded = io_node::encode(
      parameters_.link.node_id,
      io_node::GripperCommand{.motion = motion, .target_width_m = command.width_m, .counter = counter_});
  if (!encoded.ok() || !bus_.send(encoded.frame, clock_.now_s() + parameters_.link.tx_deadline_s)) {
    ++dropped_commands_;
    return;
  }
  ++counter_;
}

CodecError CanGripper::receive(const CanFrame& frame, double now_s) noexcept {
  const float max_width_m = parameters_.max_width_m;
  return receive_device_frame<io_node::GripperStatus>(
      parameters_.link.node_id, frame, now_s, sample_,
      [max_width_m](const io_node::GripperStatus& message, GripperState& state) {
        state = {message.width_m, message.width_state != io_node::GripperWidthState::none};
        const SampleStatus status = to_sample_status(message.status);
        return status == SampleStatus::ok && state.width_m > max_width_m ? SampleStatus::out_of_range : status;
      });
}

}  // namespace leash::hal::can
