#pragma once
// hal::can::CanBus in memory, for unit tests of the CAN drivers and the emulated devices without sockets. It records
// every frame sent; connected to a peer, it also queues them for the peer's next poll(), so a driver and an emulated
// device can talk as over a bus, one poll at a time and in order.

#include <cstdint>
#include <utility>
#include <vector>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/can/transport/frame_dispatcher.hpp"
#include "hal/can/transport/transport_counters.hpp"

namespace leash::test {

class FakeCanBus final : public hal::can::CanBus {
 public:
  std::vector<hal::can::CanFrame> sent;
  std::vector<double> deadlines_s;
  bool refuse_sends = false;  ///< send() returns false and records nothing, as a full TX ring would
  bool bus_off_now = false;
  hal::can::RxCounters rx;

  /// Frames this bus sends also reach `peer` at its next poll(); connect both ways for a two-way bus.
  void connect(FakeCanBus& peer) noexcept { peer_ = &peer; }

  bool send(const hal::can::CanFrame& frame, double deadline_s) noexcept override {
    if (refuse_sends) return false;
    sent.push_back(frame);
    deadlines_s.push_back(deadline_s);
    if (peer_ != nullptr) peer_->inbox_.push_back(frame);
    return true;
  }
  bool bus_off() const noexcept override { return bus_off_now; }
  bool subscribe(std::uint32_t frame_id, hal::can::CanReceiver& receiver) noexcept override {
    return dispatcher_.subscribe(frame_id, receiver);
  }

  /// Hands one frame to its subscriber now, as a received frame.
  void deliver(const hal::can::CanFrame& frame, double now_s) { dispatcher_.dispatch(frame, now_s, rx); }
  /// Delivers every frame the peer sent since the last poll().
  void poll(double now_s) {
    const std::vector<hal::can::CanFrame> frames = std::move(inbox_);
    inbox_.clear();
    for (const hal::can::CanFrame& frame : frames) deliver(frame, now_s);
  }

  /// The frames sent with this id, oldest first.
  std::vector<hal::can::CanFrame> sent_with_id(std::uint32_t frame_id) const {
    std::vector<hal::can::CanFrame> matching;
    for (const hal::can::CanFrame& frame : sent) {
      if (frame.id == frame_id) matching.push_back(frame);
    }
    return matching;
  }

 private:
  hal::can::FrameDispatcher dispatcher_;
  FakeCanBus* peer_ = nullptr;
  std::vector<hal::can::CanFrame> inbox_;
};

}  // namespace leash::test
