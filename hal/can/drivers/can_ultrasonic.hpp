#pragma once
// The range sensor on the IO node (Ultrasonic frame, 50 ms): hal::Ultrasonic on CAN.

#include "hal/can/drivers/io_node_device.hpp"
#include "hal/ultrasonic.hpp"

namespace leash::hal::can {

struct CanUltrasonicParameters {
  IoNodeLink link;
  /// Closer than this the sensor cannot measure (the simulated one reads from 0.02 m): such a range is
  /// out_of_range even when the node calls it Ok.
  float min_range_m = 0.02F;
};

struct UltrasonicJudge {
  float min_range_m = 0.02F;
  SampleStatus operator()(const io_node::Ultrasonic& message, float& range_m) const noexcept;
};

class CanUltrasonic final : public Ultrasonic, public IoNodeDevice<io_node::Ultrasonic, float, UltrasonicJudge> {
 public:
  CanUltrasonic(CanBus& bus, const Clock& clock, const CanUltrasonicParameters& parameters = {})
      : IoNodeDevice(bus, clock, parameters.link, {parameters.min_range_m}) {}

  Sample<float> read() noexcept override { return latest(); }
};

}  // namespace leash::hal::can
