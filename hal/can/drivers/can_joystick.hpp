#pragma once
// The teacher's joystick on the IO node (Joystick frame, 20 ms): hal::Joystick on CAN.

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/joystick.hpp"

namespace leash::hal::can {

/// Axes beyond [-1, 1] are out of the codec's range and so out_of_range; the wire's 16 buttons fill the low bits.
class CanJoystick final : public Joystick, public CanReceiver {
 public:
  /// Subscribes to the node's Joystick frame; bus and clock (the clock of the bus's poll()) must outlive it.
  CanJoystick(CanBus& bus, const Clock& clock, const IoNodeLink& link = {});

  Sample<JoystickState> read() noexcept override { return sample_.read(clock_.now_s(), bus_.bus_off()); }
  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  const DeviceSample<JoystickState>& device() const noexcept { return sample_; }

 private:
  const CanBus& bus_;
  const Clock& clock_;
  IoNodeLink link_;
  DeviceSample<JoystickState> sample_;
};

}  // namespace leash::hal::can
