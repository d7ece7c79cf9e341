#pragma once
// Frames that could not be written at once wait here, each with its deadline: a fixed ring, so sending never
// allocates and never blocks the control loop. A frame still waiting at its deadline is dropped and counted.

#include <array>
#include <cstddef>

#include "hal/can/codec/can_frame.hpp"
#include "hal/can/transport/transport_counters.hpp"

namespace leash::hal::can {

/// What became of one write attempt.
enum class WriteResult {
  written,
  retry,   ///< transient (socket buffer full, link down, bus-off): keep it until its deadline
  failed,  ///< for good (a frame the interface refuses): drop it and count an error
};

class TxQueue {
 public:
  static constexpr std::size_t kCapacity = 64;  ///< about 30 ms of leash's own traffic (docs/can/protocol.md rates)

  /// Queues the frame; false (and a count) when the ring is full.
  bool push(const CanFrame& frame, double deadline_s, TxCounters& counters) noexcept;

  /// Drops every frame past its deadline, then writes the rest oldest first until one must wait (retry).
  /// `write` is callable as WriteResult(const CanFrame&).
  template <typename Write>
  void flush(double now_s, Write&& write, TxCounters& counters) noexcept {
    while (size_ > 0) {
      const Entry& oldest = entries_[head_];
      if (now_s > oldest.deadline_s) {
        ++counters.dropped_deadline;
        pop();
        continue;
      }
      const WriteResult result = write(oldest.frame);
      if (result == WriteResult::retry) return;
      if (result == WriteResult::written) ++counters.sent;
      if (result == WriteResult::failed) ++counters.errors;
      pop();
    }
  }

  std::size_t size() const noexcept { return size_; }

 private:
  struct Entry {
    CanFrame frame;
    double deadline_s = 0.0;
  };
  void pop() noexcept {
    head_ = (head_ + 1) % kCapacity;
    --size_;
  }

  std::array<Entry, kCapacity> entries_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace leash::hal::can
