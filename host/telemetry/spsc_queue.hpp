#pragma once
// A bounded single-producer single-consumer ring of trivially copyable values: fixed memory, no lock, no
// allocation. The control thread is the only producer; the publisher thread the only consumer. A full ring
// refuses the value (the caller counts the drop) instead of waiting.

#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace leash::telemetry {

template <class Value, std::size_t Capacity>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<Value>);
  static_assert(Capacity >= 1);

 public:
  /// Producer side. false: the ring is full and `value` was not queued.
  bool try_push(const Value& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == Capacity) return false;
    slots_[head % Capacity] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer side. false: the ring is empty.
  bool try_pop(Value& value) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    value = slots_[tail % Capacity];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  bool empty() const { return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_acquire); }
  /// Producer side: the next try_push would fail.
  bool full() const {
    return head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire) == Capacity;
  }
  static constexpr std::size_t capacity() { return Capacity; }

 private:
  // Producer and consumer indices on their own cache lines, so the two threads do not share one.
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  std::array<Value, Capacity> slots_{};
};

}  // namespace leash::telemetry
