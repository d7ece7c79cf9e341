#pragma once
// The camera's pan servo on the IO node: Pan_Command out every control step, Pan_Status (20 ms) in.

#include "firmware/io/device_values.hpp"
#include "hal/can/drivers/io_node_device.hpp"
#include "hal/pan_servo.hpp"

namespace leash::hal::can {

struct CanPanServoParameters {
  IoNodeLink link;
  /// A reported angle beyond +-this is out_of_range: the controller's travel is +-170 degrees (2.967 rad), plus a
  /// little for the servo overshooting its end stop.
  float max_angle_rad = 3.0F;
};

struct PanServoJudge {
  float max_angle_rad = 3.0F;
  SampleStatus operator()(const io_node::PanStatus& message, PanServoState& state) const noexcept;
};

class CanPanServo final : public PanServo, public IoNodeDevice<io_node::PanStatus, PanServoState, PanServoJudge> {
 public:
  CanPanServo(CanBus& bus, const Clock& clock, const CanPanServoParameters& parameters = {})
      : IoNodeDevice(bus, clock, parameters.link, {parameters.max_angle_rad}) {}

  /// Sends Pan_Command; a target outside [-pi, pi], a speed outside (0, 20] rad/s or a frame the bus drops is counted
  /// in dropped_commands().
  void command(float angle_rad, float speed_radps) noexcept override {
    send(io_node::PanCommand{.target_angle_rad = angle_rad, .speed_limit_radps = speed_radps});
  }
  Sample<PanServoState> read() noexcept override { return latest(); }
};

}  // namespace leash::hal::can
