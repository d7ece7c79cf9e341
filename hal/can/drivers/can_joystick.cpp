#include "hal/can/drivers/can_joystick.hpp"

namespace leash::hal::can {

CanJoystick::CanJoystick(CanBus& bus, const Clock& clock, const IoNodeLink& link)
    : bus_(bus),
      clock_(clock),
      link_(link),
      sample_(io_node::layouts::kJoystick, link.stale_after_periods) {
  subscribe_or_throw(bus, link.node_id, io_node::layouts::kJoystick, *this);
}

CodecError CanJoystick::receive(const CanFrame& frame, double now_s) noexcept {
  return receive_device_frame<io_node::Joystick>(link_.node_id, frame, now_s, sample_,
                                                 [](const io_node::Joystick& message, JoystickState& state) {
                                                   for (int i = 0; i < JoystickState::kAxisCount; ++i) {
                                                     state.axes[i] = message.axes[i];
                                                   }
                                                   state.buttons = message.buttons;
                                                   state.connected = message.connected;
                                                   return to_sample_status(message.status);
                                                 });
}

}  // namespace leash::hal::can
