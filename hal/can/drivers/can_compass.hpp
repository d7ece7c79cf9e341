#pragma once
// The compass on the IO node (Compass frame, 20 ms): hal::Compass on CAN.

#include "firmware/io/sample.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/compass.hpp"

namespace leash::hal::can {

/// The heading's range, [0, 2 pi), is the codec's: a raw value beyond it is out_of_range.
class CanCompass final : public Compass, public CanReceiver {
 public:
  /// Subscribes to the node's Compass frame; bus and clock (the clock of the bus's poll()) must outlive it.
  CanCompass(CanBus& bus, const Clock& clock, const IoNodeLink& link = {});

  Sample<float> read() noexcept override { return sample_.read(clock_.now_s(), bus_.bus_off()); }
  CodecError receive(const CanFrame& frame, double now_s) noexcept override;

  const DeviceSample<float>& device() const noexcept { return sample_; }

 private:
  const CanBus& bus_;
  const Clock& clock_;
  IoNodeLink link_;
  DeviceSample<float> sample_;
};

}  // namespace leash::hal::can
