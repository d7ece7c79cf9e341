#pragma once
// The newest value from one producer thread to one consumer thread, wait-free on both sides (a triple buffer):
// the producer never waits for the consumer and a value not yet taken is replaced, not queued. For commands
// where only the newest counts (host/telemetry/remote_joystick.hpp: Cyclone's listener thread in, the control
// loop's read() out).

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
    slots_[back_] = value;
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }

  /// Consumer side: true and the newest value when one was stored since the previous take.
  bool take(Value& value) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    value = slots_[front_];
    return true;
  }

 private:
  // Three slots: the producer's back, the consumer's front, and the middle they swap through; the middle's index
  // carries kFresh while it holds a value the consumer has not taken.
  static constexpr unsigned kIndex = 3U;
  static constexpr unsigned kFresh = 4U;
  std::array<Value, 3> slots_{};
  alignas(64) std::atomic<unsigned> middle_{1U};
  alignas(64) unsigned back_ = 0U;
  alignas(64) unsigned front_ = 2U;
};

}  // namespace leash::telemetry
