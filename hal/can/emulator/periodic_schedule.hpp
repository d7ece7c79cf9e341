#pragma once
// When a device sends its next periodic frame: every period_s on a fixed grid, so the rate holds however often the
// emulator's loop runs. After a stall of more than a period it starts a new grid instead of sending a burst.

namespace leash::hal::can::emulator {

class PeriodicSchedule {
 public:
  explicit PeriodicSchedule(double period_s) noexcept : period_s_(period_s) {}

  /// True once per period: at the first call, then whenever the next slot has come.
  bool due(double now_s) noexcept {
    if (started_ && now_s < next_s_) return false;
    next_s_ = started_ && now_s - next_s_ < period_s_ ? next_s_ + period_s_ : now_s + period_s_;
    started_ = true;
    return true;
  }

  double period_s() const noexcept { return period_s_; }

 private:
  double period_s_;
  double next_s_ = 0.0;
  bool started_ = false;
};

}  // namespace leash::hal::can::emulator
