#pragma once
// The newest value from one producer to one consumer, lock-free on both sides (a triple buffer): the producer
// never waits for the consumer and a value not yet taken is replaced, not queued. For commands where only the
// newest counts: remote teaching's joystick (host/telemetry/remote_joy_channel.hpp), stored by the DDS process
// and taken by the control loop's read(), in shared memory.
//
// The three slots' roles (the producer's back, the consumer's front, the middle they swap through) and the flag
// saying the middle holds a value not yet taken all live in one atomic word, changed only by compare-and-swap.
// So either side can stop between any two instructions, killed with its process, and the other finds the word
// whole: a producer killed while it copies into its back slot has published nothing, and the producer started
// after it reads which slot is its own from the word. Address-free: it works mapped into two processes.

#include <array>
#include <atomic>
#include <type_traits>

namespace leash::telemetry {

template <class Value>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<Value>);

 public:
  /// Producer side: `value` becomes the newest, replacing one the consumer has not taken.
  void store(const Value& value) noexcept {
    unsigned roles = roles_.load(std::memory_order_acquire);
    // The back slot is the producer's alone (only store() changes which one it is), so a failed exchange below
    // leaves it ours and written.
    slots_[back(roles)] = value;
    while (!roles_.compare_exchange_weak(roles, with(middle(roles), back(roles), front(roles)) | kFresh,
                                         std::memory_order_acq_rel, std::memory_order_acquire)) {
    }
  }

  /// Consumer side: true and the newest value when one was stored since the previous take.
  bool take(Value& value) noexcept {
    unsigned roles = roles_.load(std::memory_order_acquire);
    unsigned taken = 0;
    do {
      if ((roles & kFresh) == 0) return false;
      taken = with(back(roles), front(roles), middle(roles));
    } while (!roles_.compare_exchange_weak(roles, taken, std::memory_order_acq_rel, std::memory_order_acquire));
    value = slots_[front(taken)];
    return true;
  }

 private:
  // The word: bits 0-1 the back slot, 2-3 the middle, 4-5 the front, bit 6 kFresh (the middle not taken yet).
  static constexpr unsigned kFresh = 1U << 6U;
  static constexpr unsigned back(unsigned roles) { return roles & 3U; }
  static constexpr unsigned middle(unsigned roles) { return (roles >> 2U) & 3U; }
  static constexpr unsigned front(unsigned roles) { return (roles >> 4U) & 3U; }
  static constexpr unsigned with(unsigned back_slot, unsigned middle_slot, unsigned front_slot) {
    return back_slot | (middle_slot << 2U) | (front_slot << 4U);
  }

  static_assert(std::atomic<unsigned>::is_always_lock_free, "a lock-based atomic would not work in shared memory");

  std::array<Value, 3> slots_{};
  alignas(64) std::atomic<unsigned> roles_{with(0U, 1U, 2U)};
};

}  // namespace leash::telemetry
