#include "host/runtime/loop_watchdog.hpp"

#include <utility>

namespace leash::runtime {
namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

LoopWatchdog::LoopWatchdog(StopAction stop_motors, const WatchdogParameters& parameters)
    : stop_motors_(std::move(stop_motors)), parameters_(parameters), last_kick_ns_(now_ns()), thread_([this] { run(); }) {}

LoopWatchdog::~LoopWatchdog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LoopWatchdog::kick() noexcept {
  last_kick_ns_.store(now_ns());
  fired_.store(false);
}

void LoopWatchdog::run() {
  const auto period = std::chrono::duration<double>(parameters_.check_period_s);
  const auto stall_ns = static_cast<std::int64_t>(parameters_.stall_after_s * 1e9);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return quit_; })) {
    const std::int64_t since_kick_ns = now_ns() - last_kick_ns_.load();
    if (since_kick_ns <= stall_ns || fired_.exchange(true)) continue;
    stop_motors_();
    last_reaction_s_.store(static_cast<double>(now_ns() - last_kick_ns_.load()) * 1e-9);
    stops_.fetch_add(1);
  }
}

}  // namespace leash::runtime
