#pragma once
// The control thread's real-time set-up: SCHED_FIFO and mlockall where the process is permitted (root, or
// CAP_SYS_NICE / CAP_IPC_LOCK, or systemd's LimitRTPRIO / LimitMEMLOCK), and one clear line where it is not. Neither
// is required: without them the loop still runs, with more jitter (docs/runtime.md has the numbers).

#include <string>

namespace leash::runtime {

struct RealtimeOutcome {
  bool fifo = false;
  bool locked = false;
  std::string message;  ///< one line: what was got and what was not, and why
};

/// priority 0 skips SCHED_FIFO; lock_memory false skips mlockall.
RealtimeOutcome enter_realtime(int priority, bool lock_memory);

}  // namespace leash::runtime
