#pragma once
// The camera's pan servo on the IO node: Pan_Command out every control step, Pan_Status (20 ms) in.

#include <cstdint>

#include "firmware/io/device_values.hpp"
#include "firmware/io/sample.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/pan_servo.hpp"

namespace leash::hal::can {

struct CanPanServoParameters {
  IoNodeLink link;
  /// A reported angle beyond +-this is out_of_range: the controller's travel is +-170 degrees (2.967 rad), plus a
  /// little for the servo overshooting its end stop.
  float max_angle_rad = 3.0F;
};

class CanPanServo final : public PanServo, public CanReceiver {
 public:
  /// Subscribes to the node's Pan_Status frame; bus and clock (the clock of the bus's poll()) must outlive it.
  CanPanServo(CanBus& bus, const Clock& clock, const CanPanServoParameters& parameters = {});

  /// Sends Pan_Command; a target outside [-pi, pi], a speed outside (0, 20] rad/s or a frame the bus drops is counted
  /// in dropped_commands().
  void command(float angle_rad, float speed_radps) noexcept override;
  Sample<PanServoState> read() noexcept override { return sample_.read(clock_.now_s(), bus_.bus_off()); }
  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  const DeviceSample<PanServoState>& device() const noexcept { return sample_; }
  std::uint64_t dropped_commands() const noexcept { return dropped_commands_; }

 private:
  CanBus& bus_;
  const Clock& clock_;
  CanPanServoParameters parameters_;
  DeviceSample<PanServoState> sample_;
  std::uint8_t counter_ = 0;
  std::uint64_t dropped_commands_ = 0;
};

}  // namespace leash::hal::can
