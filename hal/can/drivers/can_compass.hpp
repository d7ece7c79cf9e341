#pragma once
// The compass on the IO node (Compass frame, 20 ms): hal::Compass on CAN.

#include "hal/can/drivers/io_node_device.hpp"
#include "hal/compass.hpp"

namespace leash::hal::can {

/// The heading as the node sends it; its range, [0, 2 pi), is the codec's: a raw value beyond it is out_of_range.
struct CompassJudge {
  SampleStatus operator()(const io_node::Compass& message, float& heading_rad) const noexcept;
};

class CanCompass final : public Compass, public IoNodeDevice<io_node::Compass, float, CompassJudge> {
 public:
  CanCompass(CanBus& bus, const Clock& clock, const IoNodeLink& link = {}) : IoNodeDevice(bus, clock, link, {}) {}

  Sample<float> read() noexcept override { return latest(); }
};

}  // namespace leash::hal::can
