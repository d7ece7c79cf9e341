#include "hal/can/drivers/can_gripper.hpp"

namespace leash::hal::can {

SampleStatus GripperJudge::operator()(const io_node::GripperStatus& message, GripperState& state) const noexcept {
  state = {message.width_m, message.width_state != io_node::GripperWidthState::none};
  const SampleStatus status = to_sample_status(message.status);
  return status == SampleStatus::ok && state.width_m > max_width_m ? SampleStatus::out_of_range : status;
}

void CanGripper::command(const GripperCommand& command) noexcept {
  if (command.action == GripperAction::hold_current) return;
  const io_node::GripperMotion motion =
      command.action == GripperAction::open ? io_node::GripperMotion::open : io_node::GripperMotion::close;
  send(io_node::GripperCommand{.motion = motion, .target_width_m = command.width_m});
}

}  // namespace leash::hal::can
