#pragma once
// The range sensor on the IO node (Ultrasonic frame, 50 ms): hal::Ultrasonic on CAN.

#include "firmware/io/sample.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/ultrasonic.hpp"

namespace leash::hal::can {

struct CanUltrasonicParameters {
  IoNodeLink link;
  /// Closer than this the sensor cannot measure (the simulated one reads from 0.02 m): such a range is
  /// out_of_range even when the node calls it Ok.
  float min_range_m = 0.02F;
};

class CanUltrasonic final : public Ultrasonic, public CanReceiver {
 public:
  /// Subscribes to the node's Ultrasonic frame; bus and clock (the clock of the bus's poll()) must outlive it.
  CanUltrasonic(CanBus& bus, const Clock& clock, const CanUltrasonicParameters& parameters = {});

  Sample<float> read() noexcept override { return sample_.read(clock_.now_s(), bus_.bus_off()); }
  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  const DeviceSample<float>& device() const noexcept { return sample_; }

 private:
  const CanBus& bus_;
  const Clock& clock_;
  CanUltrasonicParameters parameters_;
  DeviceSample<float> sample_;
};

}  // namespace leash::hal::can
