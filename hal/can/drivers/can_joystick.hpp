#pragma once
// The teacher's joystick on the IO node (Joystick frame, 20 ms): hal::Joystick on CAN.

#include "firmware/io/device_values.hpp"
#include "hal/can/drivers/io_node_device.hpp"
#include "hal/joystick.hpp"

namespace leash::hal::can {

/// Axes beyond [-1, 1] are out of the codec's range and so out_of_range; the wire's 16 buttons fill the low bits.
struct JoystickJudge {
  SampleStatus operator()(const io_node::Joystick& message, JoystickState& state) const noexcept;
};

class CanJoystick final : public Joystick, public IoNodeDevice<io_node::Joystick, JoystickState, JoystickJudge> {
 public:
  CanJoystick(CanBus& bus, const Clock& clock, const IoNodeLink& link = {}) : IoNodeDevice(bus, clock, link, {}) {}

  Sample<JoystickState> read() noexcept override { return latest(); }
};

}  // namespace leash::hal::can
