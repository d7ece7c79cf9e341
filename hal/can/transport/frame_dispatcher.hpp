#pragma once
// The frame id -> driver table behind CanBus::subscribe: a fixed array, so dispatching allocates nothing. It counts
// every frame by what became of it, and knows the nodes whose ids the socket filter must let through.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/transport/can_bus.hpp"
#include "hal/can/transport/transport_counters.hpp"

namespace leash::hal::can {

class FrameDispatcher {
 public:
  /// Two ODrive axes, five IO-node devices and the emulator's command ids fit with room to spare.
  static constexpr std::size_t kMaxSubscriptions = 32;

  bool subscribe(std::uint32_t frame_id, CanReceiver& receiver) noexcept;

  /// Hands the frame to its subscriber and counts the outcome in `counters` (frames, dispatched, unknown_id,
  /// wrong_length, decode_errors).
  void dispatch(const CanFrame& frame, double now_s, RxCounters& counters) const noexcept;

  /// The distinct node ids of the subscribed frames, in subscription order, written to `nodes`; returns how many.
  std::size_t nodes(std::span<std::uint8_t, kMaxSubscriptions> nodes) const noexcept;

 private:
  struct Subscription {
    std::uint32_t frame_id = 0;
    CanReceiver* receiver = nullptr;
  };

  std::array<Subscription, kMaxSubscriptions> subscriptions_{};
  std::size_t count_ = 0;
};

}  // namespace leash::hal::can
