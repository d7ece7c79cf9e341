#pragma once
// The watchdog of the onboard runtime (issue 6): a thread that stops the motors when the control loop stalls. The
// loop kicks it once per step; when no kick has come for stall_after_s, the watchdog calls the stop action itself,
// from its own thread, once per stall (it re-arms on the next kick). It checks every check_period_s, so a stall is
// acted on within stall_after_s + check_period_s of the last kick: 0.15 + 0.02 s by default, inside the 200 ms the
// issue asks for. The stop action must be safe to call from another thread than the loop's and must not need the
// loop to get on the wire: the runtime gives it RobotDevices::emergency_stop(), which on CAN writes the stop frames
// on a socket of its own (hal/can/drivers/odrive_emergency_stop.hpp).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace leash::runtime {

struct WatchdogParameters {
  double stall_after_s = 0.15;   ///< three control periods at 20 Hz
  double check_period_s = 0.02;
};

class LoopWatchdog {
 public:
  using StopAction = std::function<void()>;

  /// Starts the thread; the first kick is implied now.
  LoopWatchdog(StopAction stop_motors, const WatchdogParameters& parameters = {});
  ~LoopWatchdog();
  LoopWatchdog(const LoopWatchdog&) = delete;
  LoopWatchdog& operator=(const LoopWatchdog&) = delete;

  /// From the control loop, once per completed step. Lock-free.
  void kick() noexcept;

  /// How many stalls the watchdog has acted on.
  std::uint64_t stops() const noexcept { return stops_.load(); }
  /// Time from the last kick to the stop action, for the last stall acted on (seconds).
  double last_reaction_s() const noexcept { return last_reaction_s_.load(); }

 private:
  using Clock = std::chrono::steady_clock;
  void run();

  StopAction stop_motors_;
  WatchdogParameters parameters_;
  std::atomic<std::int64_t> last_kick_ns_;
  std::atomic<bool> fired_{false};
  std::atomic<std::uint64_t> stops_{0};
  std::atomic<double> last_reaction_s_{0.0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace leash::runtime
