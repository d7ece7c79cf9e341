#pragma once
// One IO-node device's sample as its driver keeps it: the last ok value and its stamp, the status of the latest
// frame, and the frame's watch. read() applies hal's rules: fault while the bus is off (the link is down), stale when
// the frame stopped coming, otherwise the latest status; a sample that is not ok keeps the last ok value and stamp.

#include <cstdint>

#include "firmware/io/sample.hpp"
#include "hal/can/codec/can_frame.hpp"
#include "hal/can/codec/io_node_layouts.hpp"
#include "hal/can/codec/io_node_messages.hpp"
#include "hal/can/drivers/periodic_frame_watch.hpp"

namespace leash::hal::can {

/// The node's own verdict as a sample status: the two enums are numbered alike (no_data is stale).
constexpr SampleStatus to_sample_status(io_node::DeviceStatus status) noexcept {
  return static_cast<SampleStatus>(status);
}

/// How often a device's frames were refused, beyond what its watch counts.
struct DeviceCounters {
  std::uint64_t out_of_range = 0;  ///< frames with a value out of range (by the codec or the driver's own limits)
  std::uint64_t faults = 0;        ///< frames whose device status was fault
  std::uint64_t malformed = 0;     ///< frames of the device's id with a wrong length
};

template <typename Value>
class DeviceSample {
 public:
  DeviceSample(const MessageLayout& layout, double stale_after_periods) noexcept
      : watch_(layout, stale_after_periods) {}

  /// A frame decoded into `value`, judged `status` (ok only for a device status Ok and a value in range).
  void update(const Value& value, SampleStatus status, std::uint8_t counter, double now_s) noexcept {
    watch_.arrived(now_s, counter);
    status_ = status;
    if (status == SampleStatus::ok) {
      sample_.value = value;
      sample_.stamp_s = now_s;
    }
    if (status == SampleStatus::out_of_range) ++counters_.out_of_range;
    if (status == SampleStatus::fault) ++counters_.faults;
  }

  /// A frame the codec refused. A value out of range still shows the device talking (the counter is byte 7 of
  /// every IO-node frame); a wrong length says nothing trustworthy and only counts.
  void reject(const CanFrame& frame, CodecError error, double now_s) noexcept {
    if (error != CodecError::out_of_range && error != CodecError::not_finite) {
      ++counters_.malformed;
      return;
    }
    watch_.arrived(now_s, frame.data[io_node::signals::kCounter.start_bit / 8U]);
    status_ = SampleStatus::out_of_range;
    ++counters_.out_of_range;
  }

  Sample<Value> read(double now_s, bool bus_off) const noexcept {
    Sample<Value> sample = sample_;
    sample.status = bus_off ? SampleStatus::fault : watch_.stale(now_s) ? SampleStatus::stale : status_;
    return sample;
  }

  const PeriodicFrameWatch& watch() const noexcept { return watch_; }
  const DeviceCounters& counters() const noexcept { return counters_; }

 private:
  PeriodicFrameWatch watch_;
  Sample<Value> sample_;
  SampleStatus status_ = SampleStatus::stale;
  DeviceCounters counters_;
};

/// The receive step every IO-node status driver shares: decode `Message`, let `judge` turn it into a value and a
/// status (SampleStatus judge(const Message&, Value&)), and record the outcome. Returns what the transport counts.
template <typename Message, typename Value, typename Judge>
CodecError receive_device_frame(std::uint8_t node_id, const CanFrame& frame, double now_s, DeviceSample<Value>& sample,
                                Judge&& judge) noexcept {
  const Decoded<Message> decoded = io_node::decode<Message>(node_id, frame);
  if (!decoded.ok()) {
    sample.reject(frame, decoded.error, now_s);
    return decoded.error;
  }
  Value value{};
  const SampleStatus status = judge(decoded.message, value);
  sample.update(value, status, decoded.message.counter, now_s);
  return CodecError::none;
}

}  // namespace leash::hal::can
