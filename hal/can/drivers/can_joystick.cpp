#include "hal/can/drivers/can_joystick.hpp"

namespace leash::hal::can {

SampleStatus JoystickJudge::operator()(const io_node::Joystick& message, JoystickState& state) const noexcept {
  for (int i = 0; i < JoystickState::kAxisCount; ++i) state.axes[i] = message.axes[i];
  state.buttons = message.buttons;
  state.connected = message.connected;
  return to_sample_status(message.status);
}

}  // namespace leash::hal::can
