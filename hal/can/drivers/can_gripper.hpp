#pragma once
// The gripper on the IO node: Gripper_Command out on a button, Gripper_Status (100 ms) in.

#include <cstdint>

#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/gripper.hpp"

namespace leash::hal::can {

struct CanGripperParameters {
  IoNodeLink link;
  /// A reported width above this is out_of_range: the jaws open to 0.10 m (GripperParameters), plus 5 mm.
  float max_width_m = 0.105F;
};

/// GripperState::holding is the node's width_state: Small or Big means the jaws stopped on an object.
class CanGripper final : public Gripper, public CanReceiver {
 public:
  /// Subscribes to the node's Gripper_Status frame; bus and clock (the clock of the bus's poll()) must outlive it.
  CanGripper(CanBus& bus, const Clock& clock, const CanGripperParameters& parameters = {});

  /// open becomes motion Open, close_small and close_big motion Close, each toward command.width_m; hold_current
  /// sends nothing. A width outside [0, 0.25] m or a frame the bus drops is counted in dropped_commands().
  void command(const GripperCommand& command) noexcept override;
  Sample<GripperState> read() noexcept override { return sample_.read(clock_.now_s(), bus_.bus_off()); }
  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  const DeviceSample<GripperState>& device() const noexcept { return sample_; }
  std::uint64_t dropped_commands() const noexcept { return dropped_commands_; }

 private:
  CanBus& bus_;
  const Clock& clock_;
  CanGripperParameters parameters_;
  DeviceSample<GripperState> sample_;
  std::uint8_t counter_ = 0;
  std::uint64_t dropped_commands_ = 0;
};

}  // namespace leash::hal::can
