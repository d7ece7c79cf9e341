#pragma once
// The gripper on the IO node: Gripper_Command out on a button, Gripper_Status (100 ms) in.

#include "firmware/io/command.hpp"
#include "firmware/io/device_values.hpp"
#include "hal/can/drivers/io_node_device.hpp"
#include "hal/gripper.hpp"

namespace leash::hal::can {

struct CanGripperParameters {
  IoNodeLink link;
  /// A reported width above this is out_of_range: the jaws open to 0.10 m (GripperParameters), plus 5 mm.
  float max_width_m = 0.105F;
};

/// GripperState::holding is the node's width_state: Small or Big means the jaws stopped on an object.
struct GripperJudge {
  float max_width_m = 0.105F;
  SampleStatus operator()(const io_node::GripperStatus& message, GripperState& state) const noexcept;
};

class CanGripper final : public Gripper, public IoNodeDevice<io_node::GripperStatus, GripperState, GripperJudge> {
 public:
  CanGripper(CanBus& bus, const Clock& clock, const CanGripperParameters& parameters = {})
      : IoNodeDevice(bus, clock, parameters.link, {parameters.max_width_m}) {}

  /// open becomes motion Open, close_small and close_big motion Close, each toward command.width_m; hold_current
  /// sends nothing. A width outside [0, 0.25] m or a frame the bus drops is counted in dropped_commands().
  void command(const GripperCommand& command) noexcept override;
  Sample<GripperState> read() noexcept override { return latest(); }
};

}  // namespace leash::hal::can
