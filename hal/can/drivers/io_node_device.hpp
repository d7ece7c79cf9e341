#pragma once
// What every IO-node device driver shares: it subscribes to its device's status frame, keeps the latest sample of
// it (DeviceSample: stale, fault and counters by hal's rules), and sends the device's commands with a rolling
// counter, counting those it could not send. A driver adds its hal interface and a Judge: how a decoded frame
// becomes its value and status, with the driver's own limits.

#include <cstdint>

#include "firmware/io/sample.hpp"
#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/device_sample.hpp"
#include "hal/can/drivers/io_node_link.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/clock.hpp"

namespace leash::hal::can {

/// `Status` is the device's status message, `Value` what its hal interface reads, `Judge` a function object
/// `SampleStatus(const Status&, Value&) const noexcept` that fills the value and says its status.
template <typename Status, typename Value, typename Judge>
class IoNodeDevice : public CanReceiver {
 public:
  /// Subscribes to the node's `Status` frame; bus and clock (the clock of the bus's poll()) must outlive it.
  IoNodeDevice(CanBus& bus, const Clock& clock, const IoNodeLink& link, const Judge& judge)
      : bus_(bus), clock_(clock), link_(link), judge_(judge), sample_(Status::kLayout, link.stale_after_periods) {
    subscribe_or_throw(bus, link.node_id, Status::kLayout, *this);
  }

  CodecError receive(const CanFrame& frame, double now_s) noexcept override {
    return receive_device_frame<Status>(link_.node_id, frame, now_s, sample_, judge_);
  }

  const DeviceSample<Value>& device() const noexcept { return sample_; }
  /// Commands that did not encode (a value outside its signal's range) or that the bus dropped; 0 for a sensor.
  std::uint64_t dropped_commands() const noexcept { return dropped_commands_; }

 protected:
  /// The sample the hal interface's read() returns.
  Sample<Value> latest() noexcept { return sample_.read(clock_.now_s(), bus_.bus_off()); }

  /// Sends `command` with the next counter, within the link's TX deadline.
  template <typename Command>
  void send(Command command) noexcept {
    command.counter = counter_;
    const Encoded encoded = io_node::encode(link_.node_id, command);
    if (!encoded.ok() || !bus_.send(encoded.frame, clock_.now_s() + link_.tx_deadline_s)) {
      ++dropped_commands_;
      return;
    }
    ++counter_;
  }

 private:
  CanBus& bus_;
  const Clock& clock_;
  IoNodeLink link_;
  Judge judge_;
  DeviceSample<Value> sample_;
  std::uint8_t counter_ = 0;
  std::uint64_t dropped_commands_ = 0;
};

}  // namespace leash::hal::can
