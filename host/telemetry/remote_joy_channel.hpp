#pragma once
// What crosses from remote teaching's DDS reader (RemoteJoyReader, in the DDS process) to the control thread's
// joystick (RemoteJoystick), in the shared memory of host/telemetry/shared_telemetry_rings.hpp: the newest command,
// whether a reader is there to deliver any, and the counts. Address-free (lock-free atomics and a LatestValue), so
// it works mapped into two processes, and whole whichever of them is killed at any point.

#include <atomic>
#include <cstdint>

#include "host/telemetry/latest_value.hpp"
#include "host/telemetry/remote_command.hpp"

namespace leash::telemetry {

struct RemoteJoyChannel {
  /// The reader's process stores each command it receives; the control thread takes the newest.
  LatestValue<RemoteCommand> newest;
  /// True while a reader is subscribed and delivering: set by the reader once it exists, cleared when it is
  /// deleted, and by the process supervisor when the reader's process dies or hangs (it cannot say so itself).
  std::atomic<bool> reader_up{false};
  /// Writers of rt/leash/remote_joy the reader has matched (after authentication and access control).
  std::atomic<std::uint32_t> matched_writers{0};
  // RemoteJoystickCounters, each written by one side: received and refused by the reader, accepted and ignored by
  // the control thread's read().
  std::atomic<std::uint64_t> received{0};
  std::atomic<std::uint64_t> refused_out_of_range{0};
  std::atomic<std::uint64_t> accepted{0};
  std::atomic<std::uint64_t> ignored_stale{0};

  /// Any thread, any process.
  RemoteJoystickCounters counters() const noexcept {
    return {received.load(std::memory_order_relaxed), refused_out_of_range.load(std::memory_order_relaxed),
            accepted.load(std::memory_order_relaxed), ignored_stale.load(std::memory_order_relaxed)};
  }

  static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<std::uint32_t>::is_always_lock_free &&
                    std::atomic<std::uint64_t>::is_always_lock_free,
                "a lock-based atomic is not address-free: it would not work in shared memory");
};

}  // namespace leash::telemetry
