#include "hal/can/transport/tx_queue.hpp"

namespace leash::hal::can {

bool TxQueue::push(const CanFrame& frame, double deadline_s, TxCounters& counters) noexcept {
  if (size_ == kCapacity) {
    ++counters.dropped_queue_full;
    return false;
  }
  entries_[(head_ + size_) % kCapacity] = {frame, deadline_s};
  ++size_;
  ++counters.queued;
  return true;
}

}  // namespace leash::hal::can
