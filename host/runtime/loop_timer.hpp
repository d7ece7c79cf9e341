#pragma once
// The control loop's clock: a fixed period on CLOCK_MONOTONIC, slept to with clock_nanosleep(TIMER_ABSTIME) so a
// step's own duration never shifts the next one. A step that ends after its successor's slot is an overrun: that
// slot is skipped (never made up with a burst of steps) and counted. The periods actually seen (wake to wake) are
// kept for the jitter report.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace leash::runtime {

struct PeriodStatistics {
  std::size_t samples = 0;
  double median_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
  double min_s = 0.0;
};

class LoopTimer {
 public:
  /// Keeps the last `kept_periods` wake-to-wake periods (reserved now: no allocation while the loop runs).
  explicit LoopTimer(double period_s, std::size_t kept_periods = 72'000);

  /// The first slot is now.
  void start();
  /// Sleeps until the next slot; returns false when a signal interrupted the sleep (the slot is still pending: call
  /// again). Counts an overrun for each slot already past.
  bool wait_next();

  double period_s() const noexcept { return period_s_; }
  std::uint64_t overruns() const noexcept { return overruns_; }
  std::uint64_t wakes() const noexcept { return wakes_; }
  /// Wake-to-wake periods seen so far (the last kept_periods of them).
  PeriodStatistics statistics() const;

 private:
  std::int64_t period_ns_;
  double period_s_;
  std::int64_t next_ns_ = 0;
  std::int64_t last_wake_ns_ = -1;
  std::uint64_t overruns_ = 0;
  std::uint64_t wakes_ = 0;
  std::vector<float> periods_s_;  ///< a ring once full
  std::size_t next_slot_ = 0;
};

}  // namespace leash::runtime
