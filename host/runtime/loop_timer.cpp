#include "host/runtime/loop_timer.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace leash::runtime {
namespace {

constexpr std::int64_t kNanosecondsPerSecond = 1'000'000'000;

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kNanosecondsPerSecond + now.tv_nsec;
}

}  // namespace

LoopTimer::LoopTimer(double period_s, std::size_t kept_periods)
    : period_ns_(static_cast<std::int64_t>(std::llround(period_s * 1e9))), period_s_(period_s) {
  periods_s_.reserve(kept_periods);
}

void LoopTimer::start() {
  next_ns_ = monotonic_ns();
  last_wake_ns_ = -1;
}

bool LoopTimer::wait_next() {
  next_ns_ += period_ns_;
  // Slots the last step ran past are skipped, not made up for.
  const std::int64_t before_ns = monotonic_ns();
  while (next_ns_ <= before_ns) {
    next_ns_ += period_ns_;
    ++overruns_;
  }
  timespec until{};
  until.tv_sec = static_cast<time_t>(next_ns_ / kNanosecondsPerSecond);
  until.tv_nsec = static_cast<long>(next_ns_ % kNanosecondsPerSecond);
  if (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
    next_ns_ -= period_ns_;
    return false;
  }
  const std::int64_t wake_ns = monotonic_ns();
  if (last_wake_ns_ >= 0) {
    const auto period = static_cast<float>(static_cast<double>(wake_ns - last_wake_ns_) * 1e-9);
    if (periods_s_.size() < periods_s_.capacity()) {
      periods_s_.push_back(period);
    } else if (!periods_s_.empty()) {
      periods_s_[next_slot_] = period;
      next_slot_ = (next_slot_ + 1) % periods_s_.size();
    }
  }
  last_wake_ns_ = wake_ns;
  ++wakes_;
  return true;
}

PeriodStatistics LoopTimer::statistics() const {
  PeriodStatistics statistics;
  if (periods_s_.empty()) return statistics;
  std::vector<float> sorted = periods_s_;
  std::sort(sorted.begin(), sorted.end());
  const auto at = [&sorted](double fraction) {
    const auto index = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size()))) - 1;
    return static_cast<double>(sorted[std::min(index, sorted.size() - 1)]);
  };
  statistics.samples = sorted.size();
  statistics.median_s = at(0.5);
  statistics.p99_s = at(0.99);
  statistics.max_s = static_cast<double>(sorted.back());
  statistics.min_s = static_cast<double>(sorted.front());
  return statistics;
}

}  // namespace leash::runtime
