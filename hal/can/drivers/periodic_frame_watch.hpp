#pragma once
// When a periodic frame last came, and whether its rolling counter skipped. A frame that has not come within
// stale_after_periods of its cycle time (from the DBC, via MessageLayout::cycle_time_ms) makes its device stale.

#include <cstdint>

#include "hal/can/codec/signal_layout.hpp"

namespace leash::hal::can {

class PeriodicFrameWatch {
 public:
  /// `layout` must be a periodic message (cycle_time_ms > 0).
  explicit PeriodicFrameWatch(const MessageLayout& layout, double stale_after_periods = 2.0) noexcept
      : timeout_s_(stale_after_periods * layout.cycle_time_ms * 1e-3) {}

  /// A frame without a counter (ODrive) arrived at now_s.
  void arrived(double now_s) noexcept {
    ++frames_;
    last_s_ = now_s;
    seen_ = true;
  }

  /// A frame with a rolling counter (IO node: +1 per frame, wrapping 255 -> 0) arrived: a skip of n counts n lost
  /// frames, the same counter again counts a repeat.
  void arrived(double now_s, std::uint8_t counter) noexcept {
    if (seen_) {
      const auto step = static_cast<std::uint8_t>(counter - last_counter_);
      if (step == 0) ++repeated_frames_;
      else lost_frames_ += step - 1U;
    }
    last_counter_ = counter;
    arrived(now_s);
  }

  /// No frame yet, or the last one is older than the timeout.
  bool stale(double now_s) const noexcept { return !seen_ || now_s - last_s_ > timeout_s_; }

  double timeout_s() const noexcept { return timeout_s_; }
  std::uint64_t frames() const noexcept { return frames_; }
  std::uint64_t lost_frames() const noexcept { return lost_frames_; }
  std::uint64_t repeated_frames() const noexcept { return repeated_frames_; }

 private:
  double timeout_s_;
  double last_s_ = 0.0;
  bool seen_ = false;
  std::uint8_t last_counter_ = 0;
  std::uint64_t frames_ = 0;
  std::uint64_t lost_frames_ = 0;
  std::uint64_t repeated_frames_ = 0;
};

}  // namespace leash::hal::can
